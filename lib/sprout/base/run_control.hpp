#pragma once
// A running plan's link to whoever started it: a request to stop (from a signal handler, another
// thread, Python's KeyboardInterrupt) that every stage honours at its next check, and the latest
// progress, which the front end polls from its own thread to draw a progress line or call a
// user's callback. The stages never print and never wait on it: reporting is a copy under a lock.
#include <atomic>
#include <cstddef>
#include <limits>
#include <mutex>
#include <string>

namespace sprout {

// Where a run stands. `stage` is "seed", "shortcut" or "refine" inside a plan; a front end that
// runs many plans (bench) names its own unit of work in `task`.
struct Progress {
  std::string stage;
  std::size_t step = 0, steps = 0;  // e.g. iteration 57 of 200; candidates refined 3 of 5
  double best = std::numeric_limits<double>::infinity();  // exact Z of the best path so far
  std::string task;                                       // e.g. "mspgpp seed 3" (bench)
  std::size_t task_index = 0, tasks = 0;                  // e.g. run 4 of 30 (bench)
};

class RunControl {
 public:
  // Any thread, or a signal handler: a lock-free atomic store and nothing else.
  void request_stop() noexcept { stop_.store(true, std::memory_order_relaxed); }
  bool stop_requested() const noexcept { return stop_.load(std::memory_order_relaxed); }

  // A stage's news: stage, step, steps and best (the task fields are kept).
  void report_stage(const std::string& stage, std::size_t step, std::size_t steps, double best);
  // The front end's unit of work (bench: one run of many).
  void report_task(const std::string& task, std::size_t index, std::size_t tasks);
  // A copy of the latest news, and how many reports have come in (0: none yet).
  Progress latest(std::size_t* reports = nullptr) const;

 private:
  static_assert(std::atomic<bool>::is_always_lock_free, "request_stop must be signal-safe");
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  Progress latest_;
  std::size_t reports_ = 0;
};

// Both null-safe: a stage without a RunControl runs to its own limits and reports to no one.
inline bool stop_requested(const RunControl* control) {
  return control && control->stop_requested();
}
inline void report_stage(RunControl* control, const std::string& stage, std::size_t step,
                         std::size_t steps, double best) {
  if (control) control->report_stage(stage, step, steps, best);
}

}  // namespace sprout
