olc_test(test_thm_optvar properties/test_thm_optvar.cpp thm:optvar)
