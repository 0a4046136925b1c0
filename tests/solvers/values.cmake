olc_test(solvers/test_values.cpp solvers)
olc_test(solvers/test_chunk_completions.cpp solvers reference)
