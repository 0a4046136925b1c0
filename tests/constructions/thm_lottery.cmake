olc_test(constructions/test_thm_lottery.cpp thm:lottery)
