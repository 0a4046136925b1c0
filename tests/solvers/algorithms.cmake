olc_test(solvers/test_algorithms.cpp solvers algorithms)
