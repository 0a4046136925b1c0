// Run control of one analysis: which stage is running, progress for a person
// watching (a sink the tool installs, e.g. a line on a terminal's standard
// error), and a deadline. The kernel's long loops call run_control().check()
// or .tick() at a coarse granularity (per start state, per chunk-tree node
// batch, per policy-iteration sweep); with no sink, deadline or memory limit
// both are a few loads. A passed deadline throws TimeoutError naming the
// stage; resident memory past the limit (read at most every 10 ms) throws
// MemoryLimitError. Memory is measured, not counted: GMP, MPFR and the
// standard library all allocate, and an address-space limit (RLIMIT_AS) can
// leave glibc's malloc spinning for a thread arena instead of failing.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include "mdp/limits.hpp"

namespace olc {

// The deadline passed while `stage` was running.
struct TimeoutError : std::runtime_error {
  std::string stage;
  explicit TimeoutError(const std::string& stage_name)
      : std::runtime_error("time limit reached while computing " + stage_name), stage(stage_name) {}
};

// The process's resident memory passed the limit while `stage` was running.
struct MemoryLimitError : std::runtime_error {
  std::string stage;
  std::uint64_t limit, resident;
  MemoryLimitError(const std::string& stage_name, std::uint64_t limit_bytes, std::uint64_t resident_bytes)
      : std::runtime_error("memory limit reached while computing " + stage_name + " (" +
                           std::to_string((resident_bytes + (1 << 20) - 1) >> 20) + " MiB resident, limit " +
                           std::to_string(limit_bytes >> 20) + " MiB)"),
        stage(stage_name),
        limit(limit_bytes),
        resident(resident_bytes) {}
};

class RunControl {
 public:
  using Clock = std::chrono::steady_clock;
  // Called with the stage, the work done and the total (0: unknown), at most
  // every `interval` (and once when a stage starts); `finished` at the end.
  struct Sink {
    std::function<void(const std::string& stage, std::uint64_t done, std::uint64_t total)> update;
    std::function<void()> finished;
    Clock::duration interval = std::chrono::milliseconds(200);
  };

  void set_deadline(std::optional<Clock::time_point> deadline) {
    deadline_ = deadline;
    arm();
  }
  void set_sink(Sink sink) {
    sink_ = std::move(sink);
    arm();
  }
  // Resident bytes the process may use; 0: no limit (set before work starts).
  void set_memory_limit(std::uint64_t bytes) {
    memory_limit_ = bytes;
    arm();
  }

  // A new stage (from the thread that runs the analysis, between loops).
  // Memory is checked first, so that what the previous stage holds is
  // reported as its own.
  void begin(const std::string& stage, std::uint64_t total = 0) {
    check_memory_now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stage_ = stage;
    }
    total_.store(total, std::memory_order_relaxed);
    done_.store(0, std::memory_order_relaxed);
    if (deadline_ && Clock::now() >= *deadline_) throw TimeoutError(stage);
    if (sink_.update) report(true);
  }
  // The total of the current stage, once known.
  void set_total(std::uint64_t total) { total_.store(total, std::memory_order_relaxed); }

  // One unit of the current stage's work is done (any thread).
  void tick(std::uint64_t units = 1) {
    done_.fetch_add(units, std::memory_order_relaxed);
    check();
  }

  // Throws TimeoutError past the deadline and MemoryLimitError past the
  // memory limit; updates the sink now and then. Does nothing unless one of
  // them is set; then one clock read (tens of nanoseconds), so callers call it
  // per unit of real work, not per step.
  void check() {
    if (!armed_.load(std::memory_order_relaxed)) return;
    const auto now = Clock::now();
    if (deadline_ && now >= *deadline_) throw TimeoutError(stage());
    if (memory_limit_) check_memory(now);
    if (sink_.update) report(false, now);
  }

  // Clears the progress display (before the report is printed).
  void finish() {
    if (sink_.finished) sink_.finished();
  }

  std::string stage() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stage_;
  }

 private:
  void arm() { armed_.store(deadline_.has_value() || sink_.update || memory_limit_ != 0, std::memory_order_relaxed); }
  // One thread at a time reads /proc/self/statm, at most every 10 ms (a read
  // costs a few microseconds).
  void check_memory(Clock::time_point now) {
    const auto ticks = now.time_since_epoch().count();
    auto next = next_memory_check_.load(std::memory_order_relaxed);
    if (ticks < next) return;
    const auto interval = std::chrono::duration_cast<Clock::duration>(std::chrono::milliseconds(10)).count();
    if (!next_memory_check_.compare_exchange_strong(next, ticks + interval, std::memory_order_relaxed)) return;
    check_memory_now();
  }
  void check_memory_now() {
    if (!memory_limit_) return;
    const std::uint64_t resident = resident_memory_bytes();
    if (resident > memory_limit_) throw MemoryLimitError(stage(), memory_limit_, resident);
  }

  void report(bool now_anyway, Clock::time_point now = Clock::now()) {
    std::unique_lock<std::mutex> lock(sink_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // another thread is printing
    if (!now_anyway && now - last_report_ < sink_.interval) return;
    last_report_ = now;
    sink_.update(stage(), done_.load(std::memory_order_relaxed), total_.load(std::memory_order_relaxed));
  }

  std::optional<Clock::time_point> deadline_;
  Sink sink_;
  std::uint64_t memory_limit_ = 0;
  std::atomic<Clock::rep> next_memory_check_{0};
  std::atomic<bool> armed_{false};
  std::atomic<std::uint64_t> done_{0}, total_{0};
  mutable std::mutex mutex_;
  std::string stage_ = "the analysis";
  std::mutex sink_mutex_;
  Clock::time_point last_report_{};
};

// The process's run control: one analysis runs at a time per tool.
inline RunControl& run_control() {
  static RunControl control;
  return control;
}

}  // namespace olc
