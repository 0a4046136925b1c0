#include "mdp/limits.hpp"

#include <atomic>
#include <thread>

namespace olc {

namespace {
std::atomic<unsigned> requested_threads{0};
std::atomic<std::uint64_t> solve_memory{default_linear_solve_memory};
}  // namespace

void set_linear_solve_memory(std::uint64_t bytes) { solve_memory = bytes; }
std::uint64_t linear_solve_memory() { return solve_memory; }

void set_worker_threads(unsigned threads) { requested_threads = threads; }

unsigned worker_threads() {
  if (unsigned n = requested_threads) return n;
  unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

}  // namespace olc
