gelmech_add_test(contact SOURCES test_pieces.cpp test_invariants.cpp test_time_step.cpp test_lanes.cpp)

# The slot contracts of contact/slots.hpp: a piece with one member missing must fail to compile with the message
# that names the slot and the member. Each case is a target outside `all`; its ctest case builds it and passes when
# the compiler's output carries the message (case 0, nothing missing, must build).
set(gelmech_contract_messages
    ""
    "the normal piece lacks `static Real stiffness"
    "a piece must declare `static constexpr bool lanes_supported`"
    "the damping piece lacks `static damping_rates<Real> rates"
    "the tangential piece lacks `static Real energy"
    "the rolling piece lacks `static coeffs mix\\(const params&, Real k_t\\)`")
list(LENGTH gelmech_contract_messages n_contract)
math(EXPR last_contract "${n_contract} - 1")
foreach(k RANGE ${last_contract})
  list(GET gelmech_contract_messages ${k} msg)
  add_executable(contract_case_${k} EXCLUDE_FROM_ALL contract/bad_piece.cpp)
  target_link_libraries(contract_case_${k} PRIVATE gelmech::gelmech)
  target_compile_definitions(contract_case_${k} PRIVATE GELMECH_CONTRACT_CASE=${k})
  set_target_properties(contract_case_${k} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  add_test(NAME contact/contract_case_${k}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target contract_case_${k})
  if(msg STREQUAL "")
    set_tests_properties(contact/contract_case_${k} PROPERTIES TIMEOUT 300)
  else()
    set_tests_properties(contact/contract_case_${k} PROPERTIES PASS_REGULAR_EXPRESSION "${msg}" TIMEOUT 300)
  endif()
  # one build of the tree at a time (concurrent `cmake --build` calls on one build folder may race)
  set_tests_properties(contact/contract_case_${k} PROPERTIES RESOURCE_LOCK gelmech_build_tree)
endforeach()
