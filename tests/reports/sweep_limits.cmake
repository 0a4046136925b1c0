# A sweep row stopped by a limit (out of memory, the chunk limit) is reported as a limit.
add_executable(test_sweep_limits reports/test_sweep_limits.cpp)
target_link_libraries(test_sweep_limits PRIVATE olc_reports GTest::gtest_main)
target_include_directories(test_sweep_limits PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(test_sweep_limits PROPERTIES LABELS reports DISCOVERY_TIMEOUT 60)
