# install(): headers, exported targets, Config + version file, pkg-config file.
include(CMakePackageConfigHelpers)
set(GELMECH_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/gelmech)  # arch-independent: header-only

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/gelmech DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ${GELMECH_EXPORTED_TARGETS} EXPORT gelmechTargets)
install(EXPORT gelmechTargets NAMESPACE gelmech:: DESTINATION ${GELMECH_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gelmechConfig.cmake.in
  ${PROJECT_BINARY_DIR}/gelmechConfig.cmake INSTALL_DESTINATION ${GELMECH_CMAKE_DIR})
# ARCH_INDEPENDENT needs CMake 3.14; a header-only package fits any architecture.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gelmechConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/gelmechConfig.cmake ${PROJECT_BINARY_DIR}/gelmechConfigVersion.cmake
  DESTINATION ${GELMECH_CMAKE_DIR})

configure_file(${PROJECT_SOURCE_DIR}/cmake/gelmech.pc.in ${PROJECT_BINARY_DIR}/gelmech.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/gelmech.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
