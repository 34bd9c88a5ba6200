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

# pkg-config: gelmech.pc (the headers, Eigen) and one file per optional part, each with what that part's CMake target
# links (gelmech-gsl: GSL; gelmech-dem: OpenMP, Random123; gelmech-protocol: nlohmann_json, xxHash). Relocatable:
# the prefix is the .pc file's folder plus the relative path below, never the configure-time prefix.
set(GELMECH_PC_DIR ${CMAKE_INSTALL_DATADIR}/pkgconfig)
file(RELATIVE_PATH GELMECH_PC_TO_PREFIX /gelmech-prefix/${GELMECH_PC_DIR} /gelmech-prefix)
string(REGEX REPLACE "/$" "" GELMECH_PC_TO_PREFIX "${GELMECH_PC_TO_PREFIX}")
function(gelmech_pkg_config name description requires cflags libs)
  set(GELMECH_PC_NAME ${name})
  set(GELMECH_PC_DESCRIPTION "${description}")
  set(GELMECH_PC_REQUIRES "${requires}")
  set(GELMECH_PC_CFLAGS "${cflags}")
  set(GELMECH_PC_LIBS "${libs}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/gelmech.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${name}.pc DESTINATION ${GELMECH_PC_DIR})
endfunction()
gelmech_pkg_config(gelmech "${PROJECT_DESCRIPTION} (header-only)" eigen3 "" "")
if(TARGET gelmech_gsl)
  gelmech_pkg_config(gelmech-gsl "gelmech's GSL quadrature backend" "gelmech gsl" " -DGELMECH_HAVE_GSL=1" "")
endif()
set(dem_cflags "")
set(dem_libs "")
if(OpenMP_CXX_FOUND)
  string(APPEND dem_cflags " ${OpenMP_CXX_FLAGS}")
  string(APPEND dem_libs " ${OpenMP_CXX_FLAGS}")
endif()
if(NOT GELMECH_RANDOM123_INCLUDE_DIR STREQUAL "/usr/include")
  string(APPEND dem_cflags " -I${GELMECH_RANDOM123_INCLUDE_DIR}")
endif()
gelmech_pkg_config(gelmech-dem "gelmech's DEM kernel (OpenMP, Random123)" gelmech "${dem_cflags}" "${dem_libs}")
if(TARGET gelmech_protocol)
  set(protocol_cflags "")
  if(NOT GELMECH_XXHASH_INCLUDE_DIR STREQUAL "/usr/include")
    set(protocol_cflags " -I${GELMECH_XXHASH_INCLUDE_DIR}")
  endif()
  gelmech_pkg_config(gelmech-protocol "gelmech's consolidation experiment (nlohmann_json, xxHash)"
                     "gelmech-dem nlohmann_json" "${protocol_cflags}" "")
endif()
