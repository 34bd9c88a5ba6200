# A downstream project that steps a DEM system (tests/package/build_types.cmake builds it in several build types).
cmake_minimum_required(VERSION 3.16)
project(gelmech_stepper LANGUAGES CXX)
add_subdirectory(${GELMECH_SOURCE_DIR} gelmech)
add_executable(stepper main.cpp)
target_link_libraries(stepper PRIVATE gelmech::dem)
