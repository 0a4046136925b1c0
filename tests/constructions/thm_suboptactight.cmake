olc_test(constructions/test_thm_suboptactight.cpp thm:suboptactight lemma:opt-comp)
