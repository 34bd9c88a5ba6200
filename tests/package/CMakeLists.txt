# Packaging tests: a downstream project builds against gelmech (1) installed to a temporary prefix and found
# with find_package, (2) pulled in with add_subdirectory; the installed pkg-config file resolves.
set(args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR})
foreach(step install find_package add_subdirectory pkg_config)
  add_test(NAME package/${step} COMMAND ${CMAKE_COMMAND} -DSTEP=${step} ${args}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
  set_tests_properties(package/${step} PROPERTIES TIMEOUT 300 LABELS package)
endforeach()
set_tests_properties(package/install PROPERTIES FIXTURES_SETUP gelmech_installed)
set_tests_properties(package/find_package package/pkg_config PROPERTIES FIXTURES_REQUIRED gelmech_installed)
set_tests_properties(package/find_package package/add_subdirectory PROPERTIES
  PASS_REGULAR_EXPRESSION "k_n = -1 must be finite and > 0")
