# Benchmarks are optional: built when Google Benchmark is installed
# (libbenchmark-dev), never run by ctest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_kernel bench_kernel.cpp)
  target_link_libraries(bench_kernel PRIVATE olc_kernel benchmark::benchmark)
endif()

# Exact V* timing driver (plain executable; needs only the solvers).
add_executable(bench_exact_solve bench_exact_solve.cpp)
target_link_libraries(bench_exact_solve PRIVATE olc_solvers)
