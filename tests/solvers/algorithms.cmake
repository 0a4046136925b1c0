olc_test(test_algorithms solvers/test_algorithms.cpp solvers algorithms)
