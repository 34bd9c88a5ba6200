# Engine-oracle reference data (tests/reference/engines): checks of the stored data that need no compiler.
#   engines/replay         independent re-implementation of docs/engines.md reproduces every stored run bitwise
#   engines/check_physics  physical sanity checks of the stored data
#   engines/files          every committed data file against the sha256 its meta file records
#   engines/verify         reruns LIGGGHTS and LAMMPS and compares with the committed files (skipped, exit 77,
#                          when the engine binaries are not installed)
# They run with Debian's /usr/bin/python3 (standard library only).
find_program(GELMECH_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GELMECH_SYSTEM_PYTHON3)
  message(STATUS "gelmech: /usr/bin/python3 not found, engine reference checks not registered")
  return()
endif()
set(_engdir ${CMAKE_CURRENT_SOURCE_DIR}/engines)
add_test(NAME engines/replay COMMAND ${GELMECH_SYSTEM_PYTHON3} ${_engdir}/replay.py WORKING_DIRECTORY ${_engdir})
add_test(NAME engines/check_physics COMMAND ${GELMECH_SYSTEM_PYTHON3} ${_engdir}/check_physics.py
         WORKING_DIRECTORY ${_engdir})
add_test(NAME engines/files COMMAND ${GELMECH_SYSTEM_PYTHON3} ${_engdir}/make_reference.py --check-files
         WORKING_DIRECTORY ${_engdir})
add_test(NAME engines/verify COMMAND ${GELMECH_SYSTEM_PYTHON3} ${_engdir}/make_reference.py --verify
         WORKING_DIRECTORY ${_engdir})
set_tests_properties(engines/replay engines/check_physics engines/files engines/verify PROPERTIES LABELS "engines"
                     TIMEOUT 300)
set_tests_properties(engines/verify PROPERTIES SKIP_RETURN_CODE 77)
