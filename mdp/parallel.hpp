// Work over start states in parallel (docs/performance.md): the per-state
// computations are independent. Results keep their order; an exception is
// rethrown in the caller, the one of the least index that threw (as a
// sequential loop would), so an error message does not depend on timing.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <type_traits>
#include <vector>

#include "mdp/limits.hpp"
#include "mdp/scalar.hpp"

namespace olc {

namespace detail {
// Runs `task` on the calling thread and on up to `helpers` threads of a
// process-wide pool, and returns when every copy has returned. The pool's
// threads live as long as the process: an analysis calls parallel_map a few
// times per instance, and a thread started per call (with its own malloc
// arena and caches) cost more than the work on small instances. A call from
// inside a task, or while another thread's call holds the pool, runs `task`
// on the calling thread alone. `task` must not throw.
void run_on_pool(unsigned helpers, const std::function<void()>& task);
}  // namespace detail

// fn(i) for i in [0, n); sequential for a scalar that is not thread safe.
template <class S, class F>
auto parallel_map(std::size_t n, F fn) -> std::vector<decltype(fn(std::size_t{}))> {
  using R = decltype(fn(std::size_t{}));
  static_assert(!std::is_same_v<R, bool>, "std::vector<bool> packs its elements into shared words: return char");
  std::vector<R> out(n);
  const unsigned threads = ScalarTraits<S>::thread_safe ? worker_threads() : 1u;
  if (threads <= 1 || n < 2) {
    for (std::size_t i = 0; i < n; ++i) out[i] = fn(i);
    return out;
  }
  // Indices are claimed in order, so when index i throws every index below
  // it has been claimed and runs to its end: the least one that throws is
  // known once all have returned, and none above it need to start.
  std::atomic<std::size_t> next{0}, stop{n};
  std::mutex error_mutex;
  std::size_t error_index = n;
  std::exception_ptr error;
  detail::run_on_pool(static_cast<unsigned>(std::min<std::size_t>(threads, n)) - 1u, [&] {
    for (std::size_t i = next++; i < stop.load(); i = next++) {
      try {
        out[i] = fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
          stop = i;
        }
      }
    }
  });
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace olc
