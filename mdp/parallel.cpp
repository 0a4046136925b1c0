#include "mdp/parallel.hpp"

#include <unistd.h>

#include <condition_variable>
#include <cstdint>
#include <thread>

namespace olc::detail {

namespace {

// True on the pool's threads, and on a caller while its task runs: a
// parallel_map inside the task runs sequentially there.
thread_local bool in_parallel_task = false;

class WorkerPool {
 public:
  // False when the pool is held by another call (the caller then works alone).
  bool try_run(unsigned helpers, const std::function<void()>& task) {
    std::unique_lock<std::mutex> hold(in_use_, std::try_to_lock);
    if (!hold.owns_lock()) return false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      while (threads_ < helpers) {
        // Detached: the pool is never destroyed, so that no exit path waits
        // on a thread (a thread blocked in wait() holds no lock at exit).
        std::thread([this] { serve(); }).detach();
        ++threads_;
      }
      task_ = &task;
      wanted_ = helpers;
      started_ = finished_ = 0;
      ++generation_;
    }
    work_.notify_all();
    in_parallel_task = true;
    task();
    in_parallel_task = false;
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_ == wanted_; });
    task_ = nullptr;
    return true;
  }

 private:
  void serve() {
    in_parallel_task = true;
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      work_.wait(lock, [&] { return generation_ != seen && started_ < wanted_; });
      seen = generation_;
      ++started_;
      const std::function<void()>* task = task_;
      lock.unlock();
      (*task)();
      lock.lock();
      if (++finished_ == wanted_) done_.notify_one();
    }
  }

  std::mutex in_use_;  // one call at a time
  std::mutex mutex_;   // guards what follows
  std::condition_variable work_, done_;
  const std::function<void()>* task_ = nullptr;
  unsigned threads_ = 0, wanted_ = 0, started_ = 0, finished_ = 0;
  std::uint64_t generation_ = 0;
};

// The pool of this process: a child of fork() has none of its parent's
// threads, so it starts a pool of its own (the parent's is abandoned).
WorkerPool& pool() {
  static std::mutex guard;
  static WorkerPool* current = nullptr;
  static pid_t owner = 0;
  std::lock_guard<std::mutex> lock(guard);
  if (!current || owner != getpid()) {
    current = new WorkerPool;
    owner = getpid();
  }
  return *current;
}

}  // namespace

void run_on_pool(unsigned helpers, const std::function<void()>& task) {
  if (helpers == 0 || in_parallel_task || !pool().try_run(helpers, task)) task();
}

}  // namespace olc::detail
