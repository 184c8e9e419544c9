#include "process_clock.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

namespace sprout::cli {
namespace {

std::optional<std::chrono::steady_clock::time_point>& process_start() {
  static std::optional<std::chrono::steady_clock::time_point> start;
  return start;
}

}  // namespace

void mark_process_start() { process_start() = std::chrono::steady_clock::now(); }

double seconds_since_process_start() {
  if (!process_start()) return 0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - *process_start())
      .count();
}

double plan_time_left(double limit) {
  // Writing the result JSON, figures and mission files and leaving main() took 5-40 ms on the
  // paper's scenario and 1000 threats (scripts/time-limits): 2 % of the limit plus 20 ms covers
  // it within the 5 % + 50 ms the limit promises.
  const double reserve = 0.02 * limit + 0.020;
  return std::max(limit - seconds_since_process_start() - reserve, 1e-3);
}

}  // namespace sprout::cli
