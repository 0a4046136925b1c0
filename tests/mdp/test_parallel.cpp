// parallel_map (mdp/parallel.hpp): every index once, results in order, the
// exception of the least index that threw, work on several threads of a pool
// that outlives a call, nested calls, and a child of fork() that has none of
// its parent's threads.
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include "mdp/parallel.hpp"

using namespace olc;

namespace test_parallel {
namespace {

// Sets the thread count for one test, and restores it at its end.
struct WorkerThreads {
  unsigned before = worker_threads();
  explicit WorkerThreads(unsigned threads) { set_worker_threads(threads); }
  ~WorkerThreads() { set_worker_threads(before); }
};

// The ids of the threads that ran some fn(i).
struct ThreadsSeen {
  std::mutex mutex;
  std::condition_variable changed;
  std::set<std::thread::id> ids;
  void add() {
    std::lock_guard<std::mutex> lock(mutex);
    ids.insert(std::this_thread::get_id());
    changed.notify_all();
  }
  // Waits (at most 10 s) until `count` threads have been seen.
  bool wait_for(std::size_t count) {
    std::unique_lock<std::mutex> lock(mutex);
    return changed.wait_for(lock, std::chrono::seconds(10), [&] { return ids.size() >= count; });
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex);
    return ids.size();
  }
};

}  // namespace

TEST(ParallelMap, EveryIndexOnceAndResultsInOrder) {
  int calls = 0;
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    WorkerThreads setting(threads);
    for (std::size_t n : {0u, 1u, 2u, 3u, 17u, 1000u}) {
      std::vector<std::atomic<int>> runs(n);
      auto out = parallel_map<Rational>(n, [&](std::size_t i) {
        ++runs[i];
        return Rational(static_cast<long>(i) * static_cast<long>(i), 7);
      });
      ASSERT_EQ(out.size(), n);
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(runs[i].load(), 1) << "threads " << threads << ", n " << n << ", index " << i;
        EXPECT_EQ(out[i], Rational(static_cast<long>(i) * static_cast<long>(i), 7));
      }
      ++calls;
    }
  }
  EXPECT_EQ(calls, 24);
}

TEST(ParallelMap, RunsOnAsManyThreadsAsSet) {
  for (unsigned threads : {2u, 3u}) {
    WorkerThreads setting(threads);
    ThreadsSeen seen;
    // Each of the first `threads` indices waits until `threads` threads have
    // run one: a sequential run would wait out the timeout and fail.
    auto reached = parallel_map<Rational>(threads, [&](std::size_t) {
      seen.add();
      return static_cast<char>(seen.wait_for(threads));
    });
    for (char r : reached) EXPECT_TRUE(r) << threads << " threads; seen " << seen.size();
  }
}

TEST(ParallelMap, ThePoolsThreadsServeLaterCalls) {
  WorkerThreads setting(2);
  // Kernel thread ids: a thread started per call would get a new one each
  // time (std::thread::id can repeat, as glibc reuses a finished thread's
  // descriptor).
  std::mutex mutex;
  std::set<pid_t> tids;
  for (int call = 0; call < 200; ++call)
    parallel_map<Rational>(4, [&](std::size_t) {
      std::lock_guard<std::mutex> lock(mutex);
      tids.insert(static_cast<pid_t>(syscall(SYS_gettid)));
      return 0;
    });
  // The caller and pool threads, of which there are never more than the
  // most helpers one call asked for (7: 8 threads, above).
  EXPECT_LE(tids.size(), 8u);
}

TEST(ParallelMap, RethrowsTheExceptionOfTheLeastIndex) {
  for (unsigned threads : {1u, 2u, 4u}) {
    WorkerThreads setting(threads);
    for (int round = 0; round < 50; ++round) {
      try {
        parallel_map<Rational>(40, [&](std::size_t i) {
          if (i == 5 || i == 9 || i == 30) throw std::runtime_error("index " + std::to_string(i));
          // Later indices finish first now and then.
          if (i < 5) std::this_thread::sleep_for(std::chrono::microseconds(50 * (5 - i)));
          return 0;
        });
        ADD_FAILURE() << "no exception, threads " << threads;
      } catch (const std::runtime_error& e) {
        ASSERT_STREQ(e.what(), "index 5") << "threads " << threads << ", round " << round;
      }
    }
  }
}

TEST(ParallelMap, NestedCallsRunAndAgree) {
  WorkerThreads setting(2);
  auto out = parallel_map<Rational>(6, [&](std::size_t i) {
    auto inner = parallel_map<Rational>(5, [&](std::size_t j) { return static_cast<int>(10 * i + j); });
    int sum = 0;
    for (int v : inner) sum += v;
    return sum;
  });
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], static_cast<int>(50 * i + 10));
}

TEST(ParallelMap, AScalarThatIsNotThreadSafeRunsOnTheCaller) {
  // MPFR's precision is per-thread state (ScalarTraits<Mpfr>::thread_safe).
  static_assert(!ScalarTraits<Mpfr>::thread_safe && ScalarTraits<double>::thread_safe);
  WorkerThreads setting(4);
  const auto caller = std::this_thread::get_id();
  auto on_caller =
      parallel_map<Mpfr>(50, [&](std::size_t) { return static_cast<char>(std::this_thread::get_id() == caller); });
  for (char c : on_caller) EXPECT_TRUE(c);
  ThreadsSeen seen;
  auto reached = parallel_map<double>(2, [&](std::size_t) {
    seen.add();
    return static_cast<char>(seen.wait_for(2));
  });
  EXPECT_TRUE(reached[0] && reached[1]);
}

TEST(ParallelMap, AChildOfForkHasAPoolOfItsOwn) {
  WorkerThreads setting(2);
  parallel_map<Rational>(4, [](std::size_t i) { return i; });  // the parent's pool exists
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(20);  // a hang fails the test instead of blocking it
    ThreadsSeen seen;
    auto reached = parallel_map<Rational>(2, [&](std::size_t) {
      seen.add();
      return static_cast<char>(seen.wait_for(2));
    });
    _exit(reached[0] && reached[1] ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child did not finish (signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0)
                                 << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace test_parallel
