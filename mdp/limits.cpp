#include "mdp/limits.hpp"

#include <atomic>
#include <thread>

namespace olc {

namespace {
std::atomic<unsigned> requested_threads{0};
}

void set_worker_threads(unsigned threads) { requested_threads = threads; }

unsigned worker_threads() {
  if (unsigned n = requested_threads) return n;
  unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

}  // namespace olc
