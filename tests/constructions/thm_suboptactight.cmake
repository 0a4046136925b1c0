olc_test(test_thm_suboptactight constructions/test_thm_suboptactight.cpp thm:suboptactight lemma:opt-comp)
