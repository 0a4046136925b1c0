# The installed package works for a project outside this build: install into
# a fresh prefix (cmake --install), configure tests/consumer against it with
# CMAKE_PREFIX_PATH, build it and run it on examples/components.json.
# With the Python module: the installed package is imported too.
set(olc_install_python_args)
if(TARGET olc_python)
  set(olc_install_python_args "-DPYTHON=${Python3_EXECUTABLE}" "-DPYTHON_DIR=${OLC_PYTHON_INSTALL_DIR}")
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} "-DOLC_BUILD_DIR=${PROJECT_BINARY_DIR}" "-DOLC_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "-DOLC_VERSION=${PROJECT_VERSION}" "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer"
                 "-DCONFIG=$<CONFIG>" "-DGENERATOR=${CMAKE_GENERATOR}" "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
                 # The consumer compiles and links like this build (a sanitizer
                 # build's libraries need the sanitizer's flags and runtime).
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 ${olc_install_python_args}
                 -P ${CMAKE_CURRENT_LIST_DIR}/ctest/run_install_test.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900)

add_test(NAME version_is_consistent
         COMMAND ${CMAKE_COMMAND} "-DOLC_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOLC_VERSION=${PROJECT_VERSION}"
                 -P ${CMAKE_CURRENT_LIST_DIR}/ctest/check_version_files.cmake)
set_tests_properties(version_is_consistent PROPERTIES LABELS install)
