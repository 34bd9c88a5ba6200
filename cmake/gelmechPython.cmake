# GELMECH_PYTHON: build the Python module `gelmech` (python/) with pybind11 for one interpreter,
# GELMECH_PYTHON3_EXECUTABLE (default Debian's /usr/bin/python3, where python3-pybind11, python3-numpy and
# python3-pytest live; a pyenv python3 first on PATH has none of them).
#
# Default: ON when everything the module needs is found (pybind11's CMake package, the interpreter's headers, NumPy,
# and gelmech::protocol for the consolidation experiment), OFF otherwise with a status message naming what is
# missing. The automatic choice is re-made at every configure until the user sets GELMECH_PYTHON, so a build folder
# configured before `apt-get install pybind11-dev python3-pybind11` turns the module on at the next configure.
# -DGELMECH_PYTHON=ON makes a missing piece a configure error.
set(GELMECH_PYTHON3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "The Python interpreter the gelmech module is built for (and its tests run with)")

set(_gelmech_python_auto OFF)
if(NOT DEFINED CACHE{GELMECH_PYTHON} OR (DEFINED CACHE{GELMECH_PYTHON_AUTO_VALUE} AND
                                          "${GELMECH_PYTHON}" STREQUAL "${GELMECH_PYTHON_AUTO_VALUE}"))
  set(_gelmech_python_auto ON)
endif()

set(_gelmech_python_missing "")
if(NOT PROJECT_IS_TOP_LEVEL AND _gelmech_python_auto)
  set(_gelmech_python_missing "gelmech is not the top-level project")
elseif(NOT _gelmech_python_auto AND NOT GELMECH_PYTHON)
  set(_gelmech_python_missing "GELMECH_PYTHON=OFF")
else()
  if(NOT EXISTS "${GELMECH_PYTHON3_EXECUTABLE}")
    set(_gelmech_python_missing "${GELMECH_PYTHON3_EXECUTABLE} (Debian: apt-get install python3)")
  else()
    # Pin FindPython3 to that interpreter, so that its headers and extension suffix are the ones used.
    set(Python3_EXECUTABLE "${GELMECH_PYTHON3_EXECUTABLE}")
    find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
    if(NOT Python3_FOUND)
      set(_gelmech_python_missing "the headers of ${GELMECH_PYTHON3_EXECUTABLE} (Debian: apt-get install python3-dev)")
    else()
      find_package(pybind11 2.6 CONFIG QUIET)
      if(NOT pybind11_FOUND)
        set(_gelmech_python_missing "pybind11 (Debian: apt-get install pybind11-dev python3-pybind11)")
      else()
        execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE _gelmech_numpy_rc
                        OUTPUT_QUIET ERROR_QUIET)
        if(NOT _gelmech_numpy_rc EQUAL 0)
          set(_gelmech_python_missing "NumPy for ${Python3_EXECUTABLE} (Debian: apt-get install python3-numpy)")
        elseif(NOT TARGET gelmech::protocol)
          set(_gelmech_python_missing "gelmech::protocol (nlohmann-json3-dev, libxxhash-dev)")
        endif()
      endif()
    endif()
  endif()
endif()

if(_gelmech_python_auto)
  if(_gelmech_python_missing STREQUAL "")
    set(_gelmech_python_value ON)
  else()
    set(_gelmech_python_value OFF)
  endif()
  set(GELMECH_PYTHON ${_gelmech_python_value} CACHE BOOL
      "Build the Python module gelmech (default: ON when pybind11 and NumPy are found for GELMECH_PYTHON3_EXECUTABLE)"
      FORCE)
  set(GELMECH_PYTHON_AUTO_VALUE ${_gelmech_python_value} CACHE INTERNAL "GELMECH_PYTHON as chosen automatically")
else()
  # The user's own choice from now on (a later -DGELMECH_PYTHON=ON is then a request, not the automatic value).
  unset(GELMECH_PYTHON_AUTO_VALUE CACHE)
  set_property(CACHE GELMECH_PYTHON PROPERTY TYPE BOOL)
  if(GELMECH_PYTHON AND NOT _gelmech_python_missing STREQUAL "")
    message(FATAL_ERROR "gelmech: GELMECH_PYTHON=ON needs ${_gelmech_python_missing}")
  endif()
endif()

if(GELMECH_PYTHON)
  message(STATUS "gelmech: Python module gelmech ON (pybind11 ${pybind11_VERSION}, ${Python3_EXECUTABLE} "
                 "${Python3_VERSION}; docs/python.md)")
elseif(PROJECT_IS_TOP_LEVEL AND NOT _gelmech_python_missing STREQUAL "GELMECH_PYTHON=OFF")
  message(STATUS "gelmech: Python module gelmech OFF: not found: ${_gelmech_python_missing}")
endif()
