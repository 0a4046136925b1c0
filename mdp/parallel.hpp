// Work over start states in parallel (docs/performance.md): the per-state
// computations are independent. Results keep their order; the first
// exception (an InputError, say) is rethrown in the caller.
#pragma once

#include <future>
#include <vector>

#include "mdp/limits.hpp"
#include "mdp/scalar.hpp"

namespace olc {

// fn(i) for i in [0, n); sequential for a scalar that is not thread safe.
template <class S, class F>
auto parallel_map(std::size_t n, F fn) -> std::vector<decltype(fn(std::size_t{}))> {
  using R = decltype(fn(std::size_t{}));
  std::vector<R> out(n);
  unsigned threads = ScalarTraits<S>::thread_safe ? worker_threads() : 1u;
  if (threads <= 1 || n < 2) {
    for (std::size_t i = 0; i < n; ++i) out[i] = fn(i);
    return out;
  }
  std::vector<std::future<void>> workers;
  for (unsigned t = 0; t < threads; ++t)
    workers.push_back(std::async(std::launch::async, [&, t] {
      for (std::size_t i = t; i < n; i += threads) out[i] = fn(i);
    }));
  for (auto& w : workers) w.get();
  return out;
}

}  // namespace olc
