olc_test(test_analysis properties/test_analysis.cpp properties)
olc_test(test_verdicts properties/test_verdicts.cpp properties verdicts)
