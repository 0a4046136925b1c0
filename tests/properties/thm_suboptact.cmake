olc_test(properties/test_thm_suboptact.cpp thm:suboptact lemma:ttvbf)
