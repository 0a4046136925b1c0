# The plot scripts' conventions: coinciding series, key colours, caption, log scale (label: reports).
add_executable(test_plot reports/test_plot.cpp)
target_link_libraries(test_plot PRIVATE olc_reports GTest::gtest_main)
target_include_directories(test_plot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(test_plot PROPERTIES LABELS reports DISCOVERY_TIMEOUT 60)
