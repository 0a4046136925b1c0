# The Python module olc (docs/python.md): the package python/olc and its
# extension _olc, built with pybind11. OLC_PYTHON is ON by default when
# pybind11 and Python's development files are found, quietly OFF otherwise.
# The interpreter is Debian's /usr/bin/python3 when it exists (its numpy and
# pytest run the tests), whatever python3 comes first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python of the olc module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(olc_python_default ON)
else()
  set(olc_python_default OFF)
endif()
option(OLC_PYTHON "Build the Python module olc (needs pybind11 and Python's development files)"
       ${olc_python_default})
if(OLC_PYTHON)
  if(NOT (Python3_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "OLC_PYTHON needs pybind11 and Python's development files "
                        "(Debian: pybind11-dev python3-dev)")
  endif()
  # Installed under the prefix as Python's own site directory is laid out;
  # PYTHONPATH=<prefix>/<this> imports it.
  set(OLC_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
      CACHE STRING "where the package olc is installed, relative to the prefix")
  add_subdirectory(python)
endif()
