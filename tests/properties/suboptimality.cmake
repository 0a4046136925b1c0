olc_test(test_suboptimality properties/test_suboptimality.cpp properties def:suboptdata def:suboptdata-complete)
