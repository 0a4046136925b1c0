# olc_sweep --instance: the algorithms over a grid of one instance, end to end.
olc_test(cli/test_olc_sweep_algorithms.cpp cli reports algorithms)
