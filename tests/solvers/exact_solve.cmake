olc_test(solvers/test_exact_solve.cpp solvers)
