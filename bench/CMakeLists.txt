# Benchmarks, never run by ctest and not built by default (the test build
# does not need them): cmake --build build --target bench_exact_solve
# (and bench_kernel when Google Benchmark, libbenchmark-dev, is installed).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_kernel EXCLUDE_FROM_ALL bench_kernel.cpp)
  target_link_libraries(bench_kernel PRIVATE olc_kernel benchmark::benchmark)
endif()

# Exact V* timing driver (plain executable; needs only the solvers).
add_executable(bench_exact_solve EXCLUDE_FROM_ALL bench_exact_solve.cpp)
target_link_libraries(bench_exact_solve PRIVATE olc_solvers)
