# thm:optvartight and its two lemmas (the castle, the flower): ctest entries added by GoogleTest filter so that each carries several labels
# (olc_test's gtest_discover_tests flattens a label list on this CMake).
olc_test_target(target constructions/test_thm_optvartight.cpp)
foreach(entry "GridBothCasesExact;thm:optvartight\\;lemma:optvar-1\\;lemma:optvar-2"
              "StatedRangeExceedsRewardScale;thm:optvartight" "BundledExampleMatches;thm:optvartight"
              "LemmaFlowerOptimalChunkValue;lemma:optvar-2")
  list(GET entry 0 name)
  list(GET entry 1 labels)
  add_test(NAME ThmOptvarTight.${name} COMMAND ${target} --gtest_filter=ThmOptvarTight.${name})
  set_tests_properties(ThmOptvarTight.${name} PROPERTIES LABELS "${labels}")
endforeach()
