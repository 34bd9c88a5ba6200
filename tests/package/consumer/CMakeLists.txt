# A tiny downstream project: uses gelmech either through find_package (installed) or add_subdirectory.
cmake_minimum_required(VERSION 3.16)
project(gelmech_consumer LANGUAGES CXX)
set(GELMECH_CONSUMER_MODE "find_package" CACHE STRING "find_package or add_subdirectory")
if(GELMECH_CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${GELMECH_SOURCE_DIR} gelmech)
else()
  find_package(gelmech 0.1 REQUIRED CONFIG)
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gelmech::dem)  # the umbrella header includes the DEM kernel
enable_testing()
add_test(NAME consumer COMMAND consumer)
