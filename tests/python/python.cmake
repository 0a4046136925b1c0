# The Python module (docs/python.md): its pytest suite, run by the Python it
# was built for, on the module in <build>/python, against olc_check.
if(TARGET olc_python)
  add_test(NAME python.module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR})
  set_tests_properties(
    python.module
    PROPERTIES LABELS python TIMEOUT 300
               ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;OLC_CHECK=$<TARGET_FILE:olc_check>;OLC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
