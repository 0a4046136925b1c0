olc_test(constructions/test_thm_optvar_covered_loop.cpp thm:optvar)
