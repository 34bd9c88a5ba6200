# gelmech example programs. Each module's examples live in examples/<module>/ with their own CMakeLists.txt.
find_package(CLI11 CONFIG REQUIRED)
file(GLOB gelmech_example_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS gelmech_example_modules)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
