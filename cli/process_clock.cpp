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

void mark_process_start() {
  process_start() = std::chrono::steady_clock::now();
}

double seconds_since_process_start() {
  if (!process_start()) return 0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - *process_start()).count();
}

double plan_time_left(double limit) {
  // For writing the result JSON, figures and mission files and leaving main(). With this
  // reserve scripts/time-limits measured every seeder and refiner at 10 and 1000 threats within
  // T + 27 ms at T = 0.5, 1 and 5 s (docs/benchmarks.md), inside the 5 % + 50 ms promised.
  const double reserve = 0.02 * limit + 0.020;
  return std::max(limit - seconds_since_process_start() - reserve, 1e-3);
}

}  // namespace sprout::cli
