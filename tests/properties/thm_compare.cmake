olc_test(properties/test_thm_compare.cpp thm:compare lemma:ns)
