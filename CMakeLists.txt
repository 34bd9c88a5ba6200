# gelmech: header-only contact mechanics and micromechanics of strongly attractive colloidal gels.
cmake_minimum_required(VERSION 3.16)
project(gelmech VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Contact mechanics and micromechanics of strongly attractive colloidal gels")

if(NOT DEFINED PROJECT_IS_TOP_LEVEL)  # CMake < 3.21
  if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
    set(PROJECT_IS_TOP_LEVEL ON)
  else()
    set(PROJECT_IS_TOP_LEVEL OFF)
  endif()
endif()

option(GELMECH_BUILD_TESTS "Build the gelmech tests" ${PROJECT_IS_TOP_LEVEL})
option(GELMECH_BUILD_BENCH "Build the gelmech benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(GELMECH_BUILD_EXAMPLES "Build the gelmech examples" ${PROJECT_IS_TOP_LEVEL})
option(GELMECH_INSTALL "Generate the install target" ${PROJECT_IS_TOP_LEVEL})
option(GELMECH_NATIVE "Compile gelmech's own programs (tests, examples, bench) for this machine's CPU: \
-march=native with floating-point contraction off (no FMA), which kept the DEM trajectories bitwise those of a portable \
build in every comparison made (docs/performance.md)" OFF)
if(GELMECH_NATIVE)
  add_compile_options(-march=native -ffp-contract=off)
endif()

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# ---- dependencies: each part links only what it needs ------------------------------------------
#   gelmech::gelmech  headers + Eigen + Boost.Math (contact laws, theory, Boost.Math quadrature)
#   gelmech::gsl      + GSL, for the GSL quadrature backend of the theory module
#   gelmech::dem      + OpenMP (if found) and Random123, for the DEM kernel
#   gelmech::protocol + nlohmann_json, for the consolidation experiment
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED)          # Boost.Math and Boost.Multiprecision are header-only
find_package(GSL)
find_package(OpenMP COMPONENTS CXX)
find_path(GELMECH_RANDOM123_INCLUDE_DIR Random123/philox.h)

add_library(gelmech INTERFACE)
add_library(gelmech::gelmech ALIAS gelmech)
target_include_directories(gelmech INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(gelmech INTERFACE cxx_std_17)
target_link_libraries(gelmech INTERFACE Eigen3::Eigen Boost::headers)
set(GELMECH_EXPORTED_TARGETS gelmech)

if(GSL_FOUND)
  add_library(gelmech_gsl INTERFACE)
  add_library(gelmech::gsl ALIAS gelmech_gsl)
  target_link_libraries(gelmech_gsl INTERFACE gelmech GSL::gsl)
  target_compile_definitions(gelmech_gsl INTERFACE GELMECH_HAVE_GSL=1)
  set_target_properties(gelmech_gsl PROPERTIES EXPORT_NAME gsl)
  list(APPEND GELMECH_EXPORTED_TARGETS gelmech_gsl)
endif()

add_library(gelmech_dem INTERFACE)
add_library(gelmech::dem ALIAS gelmech_dem)
target_link_libraries(gelmech_dem INTERFACE gelmech)
if(NOT GELMECH_RANDOM123_INCLUDE_DIR)
  message(FATAL_ERROR "gelmech: Random123 not found (Debian: apt-get install librandom123-dev)")
endif()
target_include_directories(gelmech_dem SYSTEM INTERFACE $<BUILD_INTERFACE:${GELMECH_RANDOM123_INCLUDE_DIR}>)
if(OpenMP_CXX_FOUND)
  target_link_libraries(gelmech_dem INTERFACE OpenMP::OpenMP_CXX)
endif()
# The DEM kernel's AVX2 pair loop (chosen at run time in baseline x86-64 builds, include/gelmech/dem/system.hpp)
# handles 32-byte vector packs; GCC warns once per translation unit how such packs would be passed between
# functions without AVX (-Wpsabi; clang says so too). They never are: all lane code is always inlined.
target_compile_options(gelmech_dem INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-psabi>)
set_target_properties(gelmech_dem PROPERTIES EXPORT_NAME dem)
list(APPEND GELMECH_EXPORTED_TARGETS gelmech_dem)

# gelmech::protocol: the consolidation experiment (gelmech::dem + nlohmann_json for scene files and results, +
# xxHash, header-only, for the checksums of checkpoints and measurement files).
find_package(nlohmann_json 3.2 QUIET)
find_path(GELMECH_XXHASH_INCLUDE_DIR xxhash.h)
if(nlohmann_json_FOUND AND NOT GELMECH_XXHASH_INCLUDE_DIR)
  message(STATUS "gelmech: xxhash.h not found: gelmech::protocol (the consolidation experiment) is not built "
                 "(Debian: apt-get install libxxhash-dev)")
endif()
if(nlohmann_json_FOUND AND GELMECH_XXHASH_INCLUDE_DIR)
  add_library(gelmech_protocol INTERFACE)
  add_library(gelmech::protocol ALIAS gelmech_protocol)
  target_link_libraries(gelmech_protocol INTERFACE gelmech_dem nlohmann_json::nlohmann_json)
  target_include_directories(gelmech_protocol SYSTEM INTERFACE $<BUILD_INTERFACE:${GELMECH_XXHASH_INCLUDE_DIR}>)
  set_target_properties(gelmech_protocol PROPERTIES EXPORT_NAME protocol)
  list(APPEND GELMECH_EXPORTED_TARGETS gelmech_protocol)
else()
  message(STATUS "gelmech: nlohmann_json not found: gelmech::protocol (the consolidation experiment) is not built "
                 "(Debian: apt-get install nlohmann-json3-dev)")
endif()

if(GELMECH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GELMECH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GELMECH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The Python module `gelmech` (pybind11 for Debian's /usr/bin/python3): ON by default when pybind11 and NumPy are
# found for that interpreter (cmake/gelmechPython.cmake says why not otherwise). After examples/, whose consolidation
# runners it shares.
include(cmake/gelmechPython.cmake)
if(GELMECH_PYTHON)
  add_subdirectory(python)
endif()
if(GELMECH_INSTALL)
  include(cmake/gelmechInstall.cmake)
endif()

# The API reference (Debian: doxygen): cmake --build build --target api_docs -> build/docs/api/html/index.html.
# Any Doxygen warning fails the target (CI builds it).
if(PROJECT_IS_TOP_LEVEL)
  find_package(Doxygen QUIET)
  if(DOXYGEN_FOUND)
    set(GELMECH_API_DOCS_DIR ${PROJECT_BINARY_DIR}/docs/api)
    configure_file(${PROJECT_SOURCE_DIR}/docs/api/Doxyfile.in ${GELMECH_API_DOCS_DIR}/Doxyfile @ONLY)
    add_custom_target(api_docs
      COMMAND ${CMAKE_COMMAND} -E make_directory ${GELMECH_API_DOCS_DIR}
      COMMAND ${DOXYGEN_EXECUTABLE} ${GELMECH_API_DOCS_DIR}/Doxyfile
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      COMMENT "gelmech: API reference with Doxygen (warnings: ${GELMECH_API_DOCS_DIR}/warnings.txt)"
      VERBATIM)
  endif()
endif()
