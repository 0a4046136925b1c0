olc_test(test_thm_ssf_bound properties/test_thm_ssf_bound.cpp thm:ssf-bound)
