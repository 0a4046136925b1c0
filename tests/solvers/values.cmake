olc_test(test_values solvers/test_values.cpp solvers)
