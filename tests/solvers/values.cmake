olc_test(test_values solvers/test_values.cpp solvers)
olc_test(test_chunk_completions solvers/test_chunk_completions.cpp solvers reference)
