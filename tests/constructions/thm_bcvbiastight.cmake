olc_test(constructions/test_thm_bcvbiastight.cpp thm:bcvbiastight)
