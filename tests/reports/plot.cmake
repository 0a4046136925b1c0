# The plot scripts' conventions: coinciding series, key colours, caption, log scale (label: reports).
olc_test(reports/test_plot.cpp reports)
target_link_libraries(test_reports PRIVATE olc_reports)
