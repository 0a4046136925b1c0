olc_test(test_reachable properties/test_reachable.cpp properties)
