olc_test(properties/test_reachable.cpp properties)
