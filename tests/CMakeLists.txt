# gelmech tests (doctest, discovered by ctest). Each module keeps its tests in tests/<module>/ with its own
# CMakeLists.txt that calls gelmech_add_test(); every test executable is built as C++17, and also as C++20 with
# GELMECH_TEST_CXX20=ON (CI does; the default build compiles each test once, so ./test.sh stays short).
find_package(doctest REQUIRED)
include(doctest)

option(GELMECH_TEST_CXX20 "Also build every test as C++20" OFF)
set(GELMECH_SANITIZE "" CACHE STRING "Sanitizers for tests, e.g. address,undefined")
set(GELMECH_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})

set(GELMECH_TEST_STANDARDS 17)
if(GELMECH_TEST_CXX20)
  list(APPEND GELMECH_TEST_STANDARDS 20)
endif()

foreach(std IN LISTS GELMECH_TEST_STANDARDS)
  add_library(gelmech_doctest_main_cxx${std} STATIC ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
  target_link_libraries(gelmech_doctest_main_cxx${std} PUBLIC doctest::doctest)
  set_target_properties(gelmech_doctest_main_cxx${std} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON
                        CXX_EXTENSIONS OFF)
endforeach()

# gelmech_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>] [TIMEOUT <s>])
# Builds test_<name> (C++17) and test_<name>_cxx20, and registers every doctest case with ctest as
# "<name>/<case>" and "<name>_cxx20/<case>".
function(gelmech_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  foreach(std IN LISTS GELMECH_TEST_STANDARDS)
    if(std STREQUAL "17")
      set(exe test_${name})
      set(prefix "${name}/")
    else()
      set(exe test_${name}_cxx${std})
      set(prefix "${name}_cxx${std}/")
    endif()
    add_executable(${exe} ${T_SOURCES})
    target_link_libraries(${exe} PRIVATE gelmech::gelmech gelmech_doctest_main_cxx${std} ${T_LIBS})
    target_include_directories(${exe} PRIVATE ${GELMECH_TEST_DIR})
    target_compile_definitions(${exe} PRIVATE GELMECH_TEST_SOURCE_DIR="${GELMECH_TEST_DIR}"
                               GELMECH_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
    set_target_properties(${exe} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    target_compile_options(${exe} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
    if(GELMECH_SANITIZE)
      target_compile_options(${exe} PRIVATE -fsanitize=${GELMECH_SANITIZE} -fno-omit-frame-pointer
                             -fno-sanitize-recover=all)
      target_link_options(${exe} PRIVATE -fsanitize=${GELMECH_SANITIZE})
    endif()
    # OpenMP settings for parallel ctest: see doctest_main.cpp. A registered case whose filter selects no test case
    # (a name CMake split at a ';') fails instead of passing without running anything.
    set(props TIMEOUT ${T_TIMEOUT} FAIL_REGULAR_EXPRESSION "test cases: +0 [|]")
    if(T_LABELS)
      list(APPEND props LABELS "${T_LABELS}")
    endif()
    doctest_discover_tests(${exe} TEST_PREFIX "${prefix}" PROPERTIES ${props})
  endforeach()
endfunction()

file(GLOB gelmech_test_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS gelmech_test_modules)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
