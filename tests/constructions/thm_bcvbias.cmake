olc_test(constructions/test_thm_bcvbias.cpp thm:bcvbias)
