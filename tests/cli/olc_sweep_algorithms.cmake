# olc_sweep --instance: the algorithms over a grid of one instance, end to end.
olc_test(test_olc_sweep_algorithms cli/test_olc_sweep_algorithms.cpp cli reports algorithms)
add_dependencies(test_olc_sweep_algorithms olc_sweep)
target_link_libraries(test_olc_sweep_algorithms PRIVATE olc_reports)
target_compile_definitions(test_olc_sweep_algorithms PRIVATE OLC_SWEEP_BINARY="$<TARGET_FILE:olc_sweep>")
