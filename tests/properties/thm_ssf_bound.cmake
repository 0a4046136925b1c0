olc_test(properties/test_thm_ssf_bound.cpp thm:ssf-bound)
