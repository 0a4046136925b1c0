olc_test(test_analysis properties/test_analysis.cpp properties)
