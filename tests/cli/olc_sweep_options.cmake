# olc_sweep's option parsing, limits and exit statuses, end to end.
olc_test(cli/test_olc_sweep_options.cpp cli reports)
