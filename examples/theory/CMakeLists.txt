# gelmech-theory: the theory calculator on the seed's Table I (run.sh's main job for now).
add_executable(gelmech-theory gelmech_theory.cpp)
target_link_libraries(gelmech-theory PRIVATE gelmech::gelmech CLI11::CLI11)
target_compile_options(gelmech-theory PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(GELMECH_BUILD_TESTS)
  # Smoke tests: defaults print e_c; a bad value names the option and exits non-zero; --out writes the CSV files.
  set(smoke ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
  add_test(NAME theory/example_defaults
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gelmech-theory> -DEXPECT_RC=0 "-DEXPECT=e_c" -P ${smoke})
  add_test(NAME theory/example_bad_value
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gelmech-theory> "-DARGS=--mu;-0.5" -DEXPECT_RC=1
                   "-DEXPECT=--mu = -0.5 must be finite and >= 0" -P ${smoke})
  add_test(NAME theory/example_bad_list
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gelmech-theory> "-DARGS=--F0;0.005,abc" -DEXPECT_RC=2
                   "-DEXPECT=--F0" -P ${smoke})
  add_test(NAME theory/example_csv_out
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gelmech-theory>
                   "-DARGS=--F0;0.005,0.025;--out;${CMAKE_CURRENT_BINARY_DIR}/smoke_out" -DEXPECT_RC=0
                   "-DEXPECT=wrote" "-DFILES=${CMAKE_CURRENT_BINARY_DIR}/smoke_out/yield_stress.csv" -P ${smoke})
  add_test(NAME theory/example_version
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:gelmech-theory> "-DARGS=--version" -DEXPECT_RC=0
                   "-DEXPECT=gelmech-theory ${PROJECT_VERSION}" -P ${smoke})
  set_tests_properties(theory/example_defaults theory/example_bad_value theory/example_bad_list
                       theory/example_csv_out theory/example_version PROPERTIES LABELS theory TIMEOUT 60)
endif()
