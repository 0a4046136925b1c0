olc_test(solvers/test_values.cpp solvers)
olc_test(solvers/test_chunk_completions.cpp solvers reference)
olc_test(solvers/test_certified_error.cpp solvers verdicts enclosures)
