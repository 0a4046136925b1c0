# Sweeps, plots and index through olc_sweep (label: reports).
# `olc_sweep --all` runs once as a ctest fixture; the suites read its files.
olc_test_target(target reports/test_sweep.cpp)
target_link_libraries(${target} PRIVATE olc_reports)
set(olc_sweep_all_dir ${CMAKE_CURRENT_BINARY_DIR}/sweep_all)
target_compile_definitions(${target} PRIVATE OLC_SWEEP_BINARY="$<TARGET_FILE:olc_sweep>"
                                              OLC_SWEEP_ALL_DIR="${olc_sweep_all_dir}")
add_dependencies(${target} olc_sweep)
add_test(NAME olc_sweep_all COMMAND olc_sweep --all --out ${olc_sweep_all_dir} --quiet)
set_tests_properties(olc_sweep_all PROPERTIES FIXTURES_SETUP olc_sweep_all LABELS reports TIMEOUT 600)
gtest_discover_tests(${target} TEST_FILTER "${target_filter}" PROPERTIES LABELS reports FIXTURES_REQUIRED olc_sweep_all DISCOVERY_TIMEOUT 60)
