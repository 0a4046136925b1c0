olc_test(properties/test_suboptimality.cpp properties def:suboptdata def:suboptdata-complete)
