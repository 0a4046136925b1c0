# olc_check --threads 1 and 4 give the same report.
olc_test(cli/test_olc_check_threads.cpp cli)
