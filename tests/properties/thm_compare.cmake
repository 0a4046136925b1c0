olc_test(test_thm_compare properties/test_thm_compare.cpp thm:compare lemma:ns)
