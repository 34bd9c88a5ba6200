# gelmech benchmarks (Google Benchmark). `cmake --build build --target bench` builds them all (they are not part of
# the default build, so ./test.sh does not wait for them; CI builds them); each module's benchmarks live in
# bench/<module>/ and add themselves to the bench target with gelmech_add_bench().
find_package(benchmark REQUIRED)
add_custom_target(bench)
function(gelmech_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} EXCLUDE_FROM_ALL ${B_SOURCES})
  target_link_libraries(${name} PRIVATE gelmech::gelmech benchmark::benchmark ${B_LIBS})
  add_dependencies(bench ${name})
endfunction()
file(GLOB gelmech_bench_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS gelmech_bench_modules)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
