# olc_search end to end (label search, plus each result's label): a short
# search per result, its written instance re-checked by the panel and olc_check.
add_executable(test_search reports/test_search.cpp)
target_link_libraries(test_search PRIVATE olc_reports GTest::gtest_main)
target_include_directories(test_search PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_search PRIVATE OLC_SEARCH_BINARY="$<TARGET_FILE:olc_search>"
                                               OLC_CHECK_BINARY="$<TARGET_FILE:olc_check>"
                                               OLC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_search olc_search olc_check)
foreach(label thm:bcvbias corollary:vb thm:suboptact thm:suboptdqc thm:compare thm:optvar thm:ssf-bound thm:ddyn-con)
  string(REGEX REPLACE "[:-]" "_" stem ${label})
  add_test(NAME search_${stem} COMMAND test_search --gtest_filter=Results/SearchFinds.*/${stem})
  set_tests_properties(search_${stem} PROPERTIES LABELS "search;${label}" TIMEOUT 60)
endforeach()
add_test(NAME search_cli COMMAND test_search --gtest_filter=SearchCli.*)
set_tests_properties(search_cli PROPERTIES LABELS "search" TIMEOUT 60)
add_test(NAME search_counterexamples COMMAND test_search --gtest_filter=SearchCounterexamples.*)
set_tests_properties(search_counterexamples PROPERTIES LABELS "search;corollary:vb;thm:suboptact;thm:compare" TIMEOUT 60)
add_test(NAME search_errata COMMAND test_search --gtest_filter=Errata.*)
set_tests_properties(search_errata PROPERTIES LABELS "search;errata;thm:optvar" TIMEOUT 60)
