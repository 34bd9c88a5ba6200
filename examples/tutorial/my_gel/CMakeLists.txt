# The tutorial's own project (docs/tutorial.md, step 5): gelmech's theory and a two-sphere DEM scene in a program of
# one's own. Uses an installed gelmech (find_package) or a source tree (-DGELMECH_SOURCE_DIR=<gelmech>).
cmake_minimum_required(VERSION 3.16)
project(my_gel LANGUAGES CXX)
if(GELMECH_SOURCE_DIR)
  add_subdirectory(${GELMECH_SOURCE_DIR} gelmech)
else()
  find_package(gelmech 0.1 REQUIRED CONFIG)
endif()
add_executable(my_gel main.cpp)
target_link_libraries(my_gel PRIVATE gelmech::dem)  # gelmech::gelmech is enough for the theory alone
