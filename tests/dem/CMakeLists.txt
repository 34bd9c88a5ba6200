gelmech_add_test(dem SOURCES test_pair_physics.cpp test_oscillators.cpp test_kernel.cpp test_invariants.cpp test_contact_forces.cpp
                 test_absent_pieces.cpp LIBS gelmech::dem TIMEOUT 600)
