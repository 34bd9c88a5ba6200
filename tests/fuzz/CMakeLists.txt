# libFuzzer harnesses (clang only: -fsanitize=fuzzer) for the inputs gelmech reads from files a user may hand it:
# the scene parser, the checkpoint reader (behind its checksum) and the LAMMPS data reader. Each ctest case replays
# the committed corpus (tests/fuzz/corpus/<name>/: seeds and every crash found, as regressions) and then fuzzes
# for GELMECH_FUZZ_SECONDS under ASan + UBSan. CI turns it on in a clang build (.ci/run); docs/fuzzing.md.
option(GELMECH_FUZZ "Build and run the libFuzzer harnesses (needs clang)" OFF)
set(GELMECH_FUZZ_SECONDS 60 CACHE STRING "Seconds each harness fuzzes per ctest run")
if(NOT GELMECH_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "gelmech: GELMECH_FUZZ needs clang (libFuzzer), this build uses ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
endif()
foreach(name scene checkpoint lammps_data)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE gelmech::protocol)
  target_compile_options(fuzz_${name} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_test(NAME fuzz/${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fuzz_${name}> -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${name} -DSECONDS=${GELMECH_FUZZ_SECONDS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(fuzz/${name} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()
