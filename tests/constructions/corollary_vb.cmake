olc_test(test_corollary_vb constructions/test_corollary_vb.cpp corollary:vb)
