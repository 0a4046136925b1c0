olc_test(test_thm_lottery constructions/test_thm_lottery.cpp thm:lottery)
