# The consolidation experiment's program (the README's main job).
if(NOT TARGET gelmech::protocol)
  return()
endif()
# The runners (one translation unit per rolling model, the six law x thermostat instantiations, most of the
# program's compile time) as an object library that the Python module links too (python/CMakeLists.txt): compiled
# once, position-independent for the module, with hidden symbols so that the code is that of a plain executable.
add_library(gelmech_consolidate_runners OBJECT run_seed.cpp run_reff.cpp run_none.cpp)
target_link_libraries(gelmech_consolidate_runners PUBLIC gelmech::protocol)
set_target_properties(gelmech_consolidate_runners PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_executable(gelmech-consolidate consolidate.cpp)
target_link_libraries(gelmech-consolidate PRIVATE gelmech_consolidate_runners gelmech::protocol CLI11::CLI11)
find_package(Threads REQUIRED)
target_link_libraries(gelmech-consolidate PRIVATE Threads::Threads)
# The figure script, found from the build tree; --plot-script overrides it.
# The figure script: next to an installed program at <bin>/../share/gelmech (the path from the binary folder to the
# data folder, as installed), else in this source tree; --plot-script overrides both.
file(RELATIVE_PATH gelmech_bin_to_data /gelmech-prefix/${CMAKE_INSTALL_BINDIR}
     /gelmech-prefix/${CMAKE_INSTALL_DATADIR}/gelmech)
target_compile_definitions(gelmech-consolidate PRIVATE
  GELMECH_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_results.py"
  GELMECH_INSTALLED_PLOT_SCRIPT="${gelmech_bin_to_data}/plot_results.py")

# Smoke test: a tiny scene through the whole protocol, results folder written.
add_test(NAME examples/consolidate_tiny
  COMMAND gelmech-consolidate --set n=300 --set "phi_targets=[0.2,0.3]" --set max_test_strain=0.01
          --set probe_every=5 --F0 0.025 --no-figures --out ${CMAKE_CURRENT_BINARY_DIR}/tiny_results)
set_tests_properties(examples/consolidate_tiny PROPERTIES PASS_REGULAR_EXPRESSION "results:" TIMEOUT 300)
add_test(NAME examples/consolidate_bad_parameter COMMAND gelmech-consolidate --set mu=-1 --out ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(examples/consolidate_bad_parameter PROPERTIES PASS_REGULAR_EXPRESSION "mu = -1" TIMEOUT 30)
add_test(NAME examples/consolidate_did_you_mean COMMAND gelmech-consolidate --sedds 2 --no-figure)
set_tests_properties(examples/consolidate_did_you_mean PROPERTIES
  PASS_REGULAR_EXPRESSION "--sedds: did you mean --seeds\\?.*--no-figure: did you mean --no-figures\\?" TIMEOUT 30)
add_test(NAME examples/consolidate_resume
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh $<TARGET_FILE:gelmech-consolidate> ${CMAKE_CURRENT_BINARY_DIR}/resume)
set_tests_properties(examples/consolidate_resume PROPERTIES PASS_REGULAR_EXPRESSION "identical" TIMEOUT 600)
add_test(NAME examples/consolidate_safety
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/safety_test.sh $<TARGET_FILE:gelmech-consolidate> ${CMAKE_CURRENT_BINARY_DIR}/safety)
set_tests_properties(examples/consolidate_safety PROPERTIES PASS_REGULAR_EXPRESSION "all safety checks passed" TIMEOUT 600)
add_test(NAME examples/consolidate_flocculation
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/flocculation_test.sh $<TARGET_FILE:gelmech-consolidate>
          ${CMAKE_CURRENT_BINARY_DIR}/flocculation)
set_tests_properties(examples/consolidate_flocculation PROPERTIES PASS_REGULAR_EXPRESSION "flocculation checks passed"
  TIMEOUT 300)
find_program(GELMECH_SYSTEM_PYTHON3_TRAJ NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GELMECH_SYSTEM_PYTHON3_TRAJ)  # Debian's interpreter: python3-gsd installs there
  add_test(NAME examples/consolidate_trajectory
    COMMAND ${GELMECH_SYSTEM_PYTHON3_TRAJ} ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_test.py
            $<TARGET_FILE:gelmech-consolidate> ${CMAKE_CURRENT_BINARY_DIR}/trajectory)
  set_tests_properties(examples/consolidate_trajectory PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# The accuracy study's test-stage comparison on identical states (docs/accuracy.md).
add_executable(gelmech-test-knobs test_knobs.cpp)
target_link_libraries(gelmech-test-knobs PRIVATE gelmech::protocol CLI11::CLI11 Threads::Threads)
add_test(NAME examples/test_knobs_tiny
  COMMAND gelmech-test-knobs --variants ${PROJECT_SOURCE_DIR}/scripts/accuracy/test_knobs.json --F0 0.025 --seeds 1
          --set n=200 --set "phi_targets=[0.2,0.26]" --set max_test_strain=0.006 --set probe_every=2
          --out ${CMAKE_CURRENT_BINARY_DIR}/test_knobs_tiny)
set_tests_properties(examples/test_knobs_tiny PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*tests.csv" TIMEOUT 300)
add_test(NAME examples/consolidate_accuracy
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/accuracy_test.sh $<TARGET_FILE:gelmech-consolidate> ${CMAKE_CURRENT_BINARY_DIR}/accuracy)
set_tests_properties(examples/consolidate_accuracy PROPERTIES PASS_REGULAR_EXPRESSION "all accuracy checks passed" TIMEOUT 300)
if(GELMECH_INSTALL)
  # The installed programs run from an unrelated prefix and find the installed figure script.
  add_test(NAME examples/installed_programs
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/installed ${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_DATADIR})
  set_tests_properties(examples/installed_programs PROPERTIES PASS_REGULAR_EXPRESSION "installed programs work"
                       TIMEOUT 300)
endif()
