olc_test(properties/test_thm_suboptdqc.cpp thm:suboptdqc)
