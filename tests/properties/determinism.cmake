olc_test(properties/test_determinism.cpp properties)
