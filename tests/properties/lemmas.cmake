# The utility lemmas: one ctest entry per lemma with its own
# label (olc_test's gtest_discover_tests flattens a list of labels on this
# CMake, so the entries are added here by GoogleTest filter).
olc_test_target(target properties/test_lemmas.cpp)
foreach(entry "LemmaMvpCp;lemma:mvp-cp" "LemmaTtvbf;lemma:ttvbf" "LemmaTvc;lemma:tvc" "LemmaDpiFdiv;lemma:dpi-fdiv"
              "LemmaOptComp;lemma:opt-comp" "LemmaNs;lemma:ns" "LemmaSsBound;lemma:ss-bound" "LemmaOptMono;lemma:opt-mono")
  list(GET entry 0 suite)
  list(GET entry 1 label)
  add_test(NAME ${suite} COMMAND ${target} --gtest_filter=${suite}.*)
  set_tests_properties(${suite} PROPERTIES LABELS "${label};lemmas")
endforeach()
