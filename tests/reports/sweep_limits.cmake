# A sweep row stopped by a limit (out of memory, the chunk limit) is reported as a limit.
olc_test(reports/test_sweep_limits.cpp reports)
target_link_libraries(test_reports PRIVATE olc_reports)
