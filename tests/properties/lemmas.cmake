# The utility lemmas: one executable, one ctest entry per lemma with its own
# label (olc_test's gtest_discover_tests flattens a list of labels on this
# CMake, so the entries are added here by GoogleTest filter).
add_executable(test_lemmas properties/test_lemmas.cpp)
target_link_libraries(test_lemmas PRIVATE olc_kernel GTest::gtest_main)
target_include_directories(test_lemmas PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(entry "LemmaMvpCp;lemma:mvp-cp" "LemmaTtvbf;lemma:ttvbf" "LemmaTvc;lemma:tvc" "LemmaDpiFdiv;lemma:dpi-fdiv"
              "LemmaOptComp;lemma:opt-comp" "LemmaNs;lemma:ns" "LemmaSsBound;lemma:ss-bound" "LemmaOptMono;lemma:opt-mono")
  list(GET entry 0 suite)
  list(GET entry 1 label)
  add_test(NAME ${suite} COMMAND test_lemmas --gtest_filter=${suite}.*)
  set_tests_properties(${suite} PROPERTIES LABELS "${label};lemmas")
endforeach()
