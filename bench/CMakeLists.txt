# Benchmarks are optional: built when Google Benchmark is installed
# (libbenchmark-dev), never run by ctest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_kernel bench_kernel.cpp)
  target_link_libraries(bench_kernel PRIVATE olc_kernel benchmark::benchmark)
endif()
