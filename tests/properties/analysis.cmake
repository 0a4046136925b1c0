olc_test(properties/test_analysis.cpp properties)
olc_test(properties/test_verdicts.cpp properties verdicts)
