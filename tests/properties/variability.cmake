olc_test(properties/test_variability.cpp def:opt-var properties)
