# The Python module `gelmech` for GELMECH_PYTHON3_EXECUTABLE (cmake/gelmechPython.cmake), built into
# <build>/python/gelmech/ next to the package's pure-Python files, so that PYTHONPATH=<build>/python imports it.
# One translation unit (src/module.cpp); the consolidation runners (the six law x thermostat instantiations) are
# linked from the program's object library, or compiled here when the examples are not built.
set(GELMECH_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/gelmech)

# NO_EXTRAS: no link-time optimisation (pybind11's default in Release), which would re-optimise the consolidation
# runners at link time and double the module's build time; the flags are the project's (Release: -O3 -DNDEBUG).
pybind11_add_module(_gelmech MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(_gelmech PRIVATE gelmech::protocol)
if(TARGET gelmech::gsl)
  target_link_libraries(_gelmech PRIVATE gelmech::gsl)  # the GSL quadrature backends of theory.sigma33_quadrature
endif()
if(TARGET gelmech_consolidate_runners)
  target_link_libraries(_gelmech PRIVATE gelmech_consolidate_runners)
else()
  target_sources(_gelmech PRIVATE ${PROJECT_SOURCE_DIR}/examples/protocol/run_seed.cpp
                 ${PROJECT_SOURCE_DIR}/examples/protocol/run_reff.cpp ${PROJECT_SOURCE_DIR}/examples/protocol/run_none.cpp)
endif()
target_include_directories(_gelmech PRIVATE ${PROJECT_SOURCE_DIR}/examples/protocol)
set_target_properties(_gelmech PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GELMECH_PYTHON_PACKAGE_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The pure-Python part of the package, copied next to the extension at every build.
file(GLOB GELMECH_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gelmech/*.py)
set(GELMECH_PYTHON_COPIED "")
foreach(src IN LISTS GELMECH_PYTHON_SOURCES)
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${GELMECH_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${GELMECH_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${src} VERBATIM)
  list(APPEND GELMECH_PYTHON_COPIED ${GELMECH_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(gelmech_python_files ALL DEPENDS ${GELMECH_PYTHON_COPIED})
add_dependencies(_gelmech gelmech_python_files)

# Installed as a package `gelmech` under <prefix>/${GELMECH_PYTHON_INSTALL_DIR} (Debian's layout for
# /usr/bin/python3 by default: PYTHONPATH=<prefix>/lib/python3/dist-packages).
if(GELMECH_INSTALL)
  set(GELMECH_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
      "Where `cmake --install` puts the Python package gelmech, relative to the prefix")
  # OPTIONAL: the headers install without a build (package/install does that); the module when it was built.
  install(TARGETS _gelmech LIBRARY DESTINATION ${GELMECH_PYTHON_INSTALL_DIR}/gelmech COMPONENT python OPTIONAL)
  install(FILES ${GELMECH_PYTHON_SOURCES} DESTINATION ${GELMECH_PYTHON_INSTALL_DIR}/gelmech COMPONENT python)
endif()

# Tests: pytest (Debian python3-pytest) with the built package first on PYTHONPATH, one ctest per test file
# (label python), and the example figure script. Each has its own pytest temporary folder in the build tree, so
# parallel ctest runs never share one.
if(GELMECH_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _gelmech_pytest_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT _gelmech_pytest_rc EQUAL 0)
    message(STATUS "gelmech: pytest not found for ${Python3_EXECUTABLE}: the Python tests are not registered "
                   "(Debian: apt-get install python3-pytest)")
  else()
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pytest)  # pytest creates only the last level of --basetemp
    file(GLOB GELMECH_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(test IN LISTS GELMECH_PYTHON_TESTS)
      get_filename_component(name ${test} NAME_WE)
      string(REGEX REPLACE "^test_" "" name ${name})
      add_test(NAME python/${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider -o console_output_style=classic
                       --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest/${name} ${test}
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set(env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_WAIT_POLICY=PASSIVE;MPLBACKEND=Agg")
      if(TARGET gelmech-consolidate)  # the scene tests compare with the program's --print-scene
        list(APPEND env "GELMECH_CONSOLIDATE=$<TARGET_FILE:gelmech-consolidate>")
      endif()
      set_tests_properties(python/${name} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${env}")
    endforeach()
  endif()
  add_test(NAME python/example_yield_stress
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/yield_stress_law.py
                   --out ${CMAKE_CURRENT_BINARY_DIR}/examples/yield_stress_law.png
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python/example_yield_stress PROPERTIES LABELS python TIMEOUT 120
    PASS_REGULAR_EXPRESSION "wrote .*yield_stress_law.png"
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endif()
