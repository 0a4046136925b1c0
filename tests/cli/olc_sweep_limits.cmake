# olc_sweep: a row stopped by a limit is a limit (exit 2), not a failed row.
olc_test(test_olc_sweep_limits cli/test_olc_sweep_limits.cpp cli reports)
add_dependencies(test_olc_sweep_limits olc_sweep)
target_compile_definitions(test_olc_sweep_limits PRIVATE OLC_SWEEP_BINARY="$<TARGET_FILE:olc_sweep>")
