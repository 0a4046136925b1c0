olc_test(test_exact_solve solvers/test_exact_solve.cpp solvers)
