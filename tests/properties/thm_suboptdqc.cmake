olc_test(test_thm_suboptdqc properties/test_thm_suboptdqc.cpp thm:suboptdqc)
