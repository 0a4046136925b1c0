# thm:optvartight and its two lemmas (the castle, the flower): one executable,
# ctest entries added by GoogleTest filter so that each carries several labels
# (olc_test's gtest_discover_tests flattens a label list on this CMake).
add_executable(test_thm_optvartight constructions/test_thm_optvartight.cpp)
target_link_libraries(test_thm_optvartight PRIVATE olc_kernel GTest::gtest_main)
target_include_directories(test_thm_optvartight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_thm_optvartight PRIVATE OLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(entry "GridBothCasesExact;thm:optvartight\\;lemma:optvar-1\\;lemma:optvar-2"
              "StatedRangeExceedsRewardScale;thm:optvartight" "BundledExampleMatches;thm:optvartight"
              "LemmaFlowerOptimalChunkValue;lemma:optvar-2")
  list(GET entry 0 name)
  list(GET entry 1 labels)
  add_test(NAME ThmOptvarTight.${name} COMMAND test_thm_optvartight --gtest_filter=ThmOptvarTight.${name})
  set_tests_properties(ThmOptvarTight.${name} PROPERTIES LABELS "${labels}")
endforeach()
