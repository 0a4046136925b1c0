olc_test(import/test_import.cpp import)
target_link_libraries(test_import PRIVATE olc_importers)
add_dependencies(test_import olc_import)
target_compile_definitions(test_import PRIVATE OLC_IMPORT_BINARY="$<TARGET_FILE:olc_import>")
