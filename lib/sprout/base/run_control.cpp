#include "sprout/base/run_control.hpp"

namespace sprout {

void RunControl::report_stage(const std::string& stage, std::size_t step, std::size_t steps,
                              double best) {
  const std::lock_guard<std::mutex> lock(mutex_);
  latest_.stage = stage;
  latest_.step = step;
  latest_.steps = steps;
  latest_.best = best;
  ++reports_;
}

void RunControl::report_task(const std::string& task, std::size_t index, std::size_t tasks) {
  const std::lock_guard<std::mutex> lock(mutex_);
  latest_.task = task;
  latest_.task_index = index;
  latest_.tasks = tasks;
  ++reports_;
}

Progress RunControl::latest(std::size_t* reports) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (reports) *reports = reports_;
  return latest_;
}

}  // namespace sprout
