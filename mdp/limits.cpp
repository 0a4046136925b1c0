#include "mdp/limits.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <thread>

namespace olc {

namespace {
std::atomic<unsigned> requested_threads{0};
std::atomic<std::uint64_t> solve_memory{default_linear_solve_memory};
}  // namespace

void set_linear_solve_memory(std::uint64_t bytes) { solve_memory = bytes; }
std::uint64_t linear_solve_memory() { return solve_memory; }

std::uint64_t resident_memory_bytes() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (!file) return 0;
  unsigned long long size = 0, resident = 0;
  const bool read = std::fscanf(file, "%llu %llu", &size, &resident) == 2;
  std::fclose(file);
  const long page = sysconf(_SC_PAGESIZE);
  return read && page > 0 ? resident * static_cast<std::uint64_t>(page) : 0;
}

void set_worker_threads(unsigned threads) { requested_threads = threads; }

unsigned worker_threads() {
  if (unsigned n = requested_threads) return n;
  unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

}  // namespace olc
