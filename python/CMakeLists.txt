# The package olc in <build>/python/olc: __init__.py (copied) and the
# extension _olc (PYTHONPATH=<build>/python imports it).
set(olc_package_dir ${PROJECT_BINARY_DIR}/python/olc)
add_custom_command(OUTPUT ${olc_package_dir}/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/olc/__init__.py
                           ${olc_package_dir}/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/olc/__init__.py)
add_custom_target(olc_python_package DEPENDS ${olc_package_dir}/__init__.py)

# NO_EXTRAS: no link-time optimisation (the kernel it calls is in static
# libraries compiled without it; LTO only slowed the link and warned).
pybind11_add_module(olc_python NO_EXTRAS olc_module.cpp)
target_link_libraries(olc_python PRIVATE olc_check_report olc_importers)
set_target_properties(olc_python PROPERTIES OUTPUT_NAME _olc LIBRARY_OUTPUT_DIRECTORY ${olc_package_dir})
add_dependencies(olc_python olc_python_package)

install(TARGETS olc_python LIBRARY DESTINATION ${OLC_PYTHON_INSTALL_DIR}/olc)
install(FILES olc/__init__.py DESTINATION ${OLC_PYTHON_INSTALL_DIR}/olc)
