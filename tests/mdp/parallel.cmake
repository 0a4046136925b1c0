# parallel_map: order, exceptions, the worker pool, nesting, fork.
olc_test(mdp/test_parallel.cpp mdp)
