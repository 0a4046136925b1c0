olc_test(properties/test_analysis.cpp properties)
olc_test(properties/test_verdicts.cpp properties verdicts)
olc_test(properties/test_enclosures.cpp properties verdicts enclosures)
# The full count of the enclosure test (docs/verdicts.md, "Tested"): 300
# instances per representation and gamma, about half an hour on one core, so
# only in a build configured with -DOLC_LONG_TESTS=ON (ctest -L enclosures_full).
option(OLC_LONG_TESTS "Register the long runs of the sampled suites (ctest -L enclosures_full)" OFF)
if(OLC_LONG_TESTS)
  add_test(NAME Enclosures.Full300 COMMAND test_properties --gtest_filter=Enclosures.*)
  set_tests_properties(Enclosures.Full300 PROPERTIES ENVIRONMENT OLC_ENCLOSURE_SEEDS=300 LABELS enclosures_full
                                                     TIMEOUT 7200)
endif()
