# olc_sweep: a row stopped by a limit is a limit (exit 2), not a failed row.
olc_test(cli/test_olc_sweep_limits.cpp cli reports)
