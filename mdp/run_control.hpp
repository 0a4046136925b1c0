// Run control of one analysis: which stage is running, progress for a person
// watching (a sink the tool installs, e.g. a line on a terminal's standard
// error), and a deadline. The kernel's long loops call run_control().check()
// or .tick() at a coarse granularity (per start state, per chunk-tree node
// batch, per policy-iteration sweep); with no sink and no deadline both are a
// few loads. A passed deadline throws TimeoutError naming the stage.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

namespace olc {

// The deadline passed while `stage` was running.
struct TimeoutError : std::runtime_error {
  std::string stage;
  explicit TimeoutError(const std::string& stage_name)
      : std::runtime_error("time limit reached while computing " + stage_name), stage(stage_name) {}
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
    armed_.store(deadline_.has_value() || sink_.update, std::memory_order_relaxed);
  }
  void set_sink(Sink sink) {
    sink_ = std::move(sink);
    armed_.store(deadline_.has_value() || sink_.update, std::memory_order_relaxed);
  }

  // A new stage (from the thread that runs the analysis, between loops).
  void begin(const std::string& stage, std::uint64_t total = 0) {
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

  // Throws TimeoutError past the deadline; updates the sink now and then.
  // Does nothing unless a deadline or a sink is set; then one clock read (tens
  // of nanoseconds), so callers call it per unit of real work, not per step.
  void check() {
    if (!armed_.load(std::memory_order_relaxed)) return;
    const auto now = Clock::now();
    if (deadline_ && now >= *deadline_) throw TimeoutError(stage());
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
  void report(bool now_anyway, Clock::time_point now = Clock::now()) {
    std::unique_lock<std::mutex> lock(sink_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // another thread is printing
    if (!now_anyway && now - last_report_ < sink_.interval) return;
    last_report_ = now;
    sink_.update(stage(), done_.load(std::memory_order_relaxed), total_.load(std::memory_order_relaxed));
  }

  std::optional<Clock::time_point> deadline_;
  Sink sink_;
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
