gelmech_add_test(dem SOURCES test_pair_physics.cpp test_oscillators.cpp test_kernel.cpp test_invariants.cpp test_contact_forces.cpp
                 test_absent_pieces.cpp test_force_terms.cpp test_plane_wall.cpp test_types.cpp
                 test_exact_checkpoint.cpp LIBS gelmech::dem TIMEOUT 600)

# The force-term contract of dem/force_terms.hpp: a term without a valid add() must fail to compile with the message
# that names it (case 0, a valid term, must build). Built as the contact slot cases are (tests/contact).
set(gelmech_term_messages
    ""
    "a force term lacks `template <bool Update> void add"
    "a force term lacks `template <bool Update> void add")
list(LENGTH gelmech_term_messages n_term)
math(EXPR last_term "${n_term} - 1")
foreach(k RANGE ${last_term})
  list(GET gelmech_term_messages ${k} msg)
  add_executable(term_contract_case_${k} EXCLUDE_FROM_ALL contract/bad_term.cpp)
  target_link_libraries(term_contract_case_${k} PRIVATE gelmech::dem)
  target_compile_definitions(term_contract_case_${k} PRIVATE GELMECH_TERM_CASE=${k})
  set_target_properties(term_contract_case_${k} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  add_test(NAME dem/term_contract_case_${k}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target term_contract_case_${k})
  if(msg STREQUAL "")
    set_tests_properties(dem/term_contract_case_${k} PROPERTIES TIMEOUT 300)
  else()
    set_tests_properties(dem/term_contract_case_${k} PROPERTIES PASS_REGULAR_EXPRESSION "${msg}" TIMEOUT 300)
  endif()
  set_tests_properties(dem/term_contract_case_${k} PROPERTIES RESOURCE_LOCK gelmech_build_tree)
endforeach()
