olc_test(test_thm_suboptact properties/test_thm_suboptact.cpp thm:suboptact lemma:ttvbf)
