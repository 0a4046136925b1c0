# olc_sweep's option parsing, limits and exit statuses, end to end.
olc_test(test_olc_sweep_options cli/test_olc_sweep_options.cpp cli reports)
add_dependencies(test_olc_sweep_options olc_sweep)
target_compile_definitions(test_olc_sweep_options PRIVATE OLC_SWEEP_BINARY="$<TARGET_FILE:olc_sweep>")
