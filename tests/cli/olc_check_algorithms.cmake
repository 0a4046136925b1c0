olc_test(cli/test_olc_check_algorithms.cpp cli algorithms)
