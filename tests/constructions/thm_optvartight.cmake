olc_test(test_thm_optvartight constructions/test_thm_optvartight.cpp thm:optvartight lemma:optvar-1 lemma:optvar-2)
