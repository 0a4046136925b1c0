olc_test(test_variability properties/test_variability.cpp def:opt-var properties)
