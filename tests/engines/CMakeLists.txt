# Step-by-step comparison of gelmech's compatibility modes with LIGGGHTS and LAMMPS on the reference scenes of
# tests/reference/engines: always against the stored engine output; live (engines re-run now) when installed.
find_package(nlohmann_json 3 REQUIRED)
gelmech_add_test(engines SOURCES test_engines.cpp LIBS gelmech::dem nlohmann_json::nlohmann_json TIMEOUT 600)

find_program(GELMECH_SYSTEM_PYTHON3_ENG NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(GELMECH_SYSTEM_PYTHON3_ENG)
  add_test(NAME engines/live
    COMMAND ${CMAKE_COMMAND} -DPYTHON=${GELMECH_SYSTEM_PYTHON3_ENG}
            -DSCRIPT_DIR=${GELMECH_TEST_DIR}/reference/engines -DOUT=${CMAKE_CURRENT_BINARY_DIR}/live
            -DTEST_EXE=$<TARGET_FILE:test_engines> -P ${CMAKE_CURRENT_SOURCE_DIR}/live.cmake)
  set_tests_properties(engines/live PROPERTIES SKIP_REGULAR_EXPRESSION "engines/live: liggghts or lmp not installed: skipped"
                                              TIMEOUT 900 LABELS "engines;live")
endif()
