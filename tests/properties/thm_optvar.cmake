olc_test(properties/test_thm_optvar.cpp thm:optvar)
