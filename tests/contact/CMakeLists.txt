gelmech_add_test(contact SOURCES test_pieces.cpp test_invariants.cpp test_time_step.cpp test_lanes.cpp)
