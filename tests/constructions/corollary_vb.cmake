olc_test(constructions/test_corollary_vb.cpp corollary:vb)
