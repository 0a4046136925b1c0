olc_test(test_thm_bcvbias constructions/test_thm_bcvbias.cpp thm:bcvbias)
