# Packaging tests: a downstream project builds against gelmech (1) installed to a temporary prefix and found
# with find_package, (2) pulled in with add_subdirectory; the installed pkg-config file resolves.
set(args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR}
         -DCXX=${CMAKE_CXX_COMPILER})
foreach(step install find_package add_subdirectory pkg_config tutorial)
  add_test(NAME package/${step} COMMAND ${CMAKE_COMMAND} -DSTEP=${step} ${args}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
  set_tests_properties(package/${step} PROPERTIES TIMEOUT 300 LABELS package)
endforeach()
set_tests_properties(package/install PROPERTIES FIXTURES_SETUP gelmech_installed)
set_tests_properties(package/find_package package/pkg_config package/tutorial PROPERTIES FIXTURES_REQUIRED
                     gelmech_installed)
set_tests_properties(package/find_package package/add_subdirectory PROPERTIES
  PASS_REGULAR_EXPRESSION "k_n = -1 must be finite and > 0")

# Every build type (Debug, RelWithDebInfo, Release, none) of a consumer that steps dem::system runs and gives the
# same states (a few minutes: four builds; CI turns it on).
option(GELMECH_TEST_BUILD_TYPES "Test a DEM consumer built in every build type" OFF)
if(GELMECH_TEST_BUILD_TYPES)
  add_test(NAME package/build_types COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
           -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/build_types.cmake)
  set_tests_properties(package/build_types PROPERTIES TIMEOUT 1800 LABELS package
                       PASS_REGULAR_EXPRESSION "every build type gives the same states")
endif()
