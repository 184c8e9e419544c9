#include "sprout/bench/run_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/base/constants.hpp"

namespace sprout {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  if (n % 2) return v[n / 2];
  const double a = v[n / 2 - 1], b = v[n / 2];
  return std::isinf(a) || std::isinf(b) ? std::max(a, b) : 0.5 * (a + b);
}

RunStatistics run_statistics(const std::vector<RunFigures>& runs) {
  RunStatistics s;
  s.runs = runs.size();
  std::vector<double> z, to_1pct, seconds, evaluations;
  double best = kInfinity;
  std::size_t length = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunFigures& r = runs[i];
    seconds.push_back(r.seconds);
    evaluations.push_back(r.evaluations);
    if (r.history) length = std::max(length, r.history->size());
    if (!r.feasible) continue;
    ++s.feasible_runs;
    z.push_back(r.z);
    to_1pct.push_back(r.iterations_to_1pct);
    if (r.z < best) {
      best = r.z;
      s.best_run = i;
    }
  }
  s.best = z.empty() ? kInfinity : *std::min_element(z.begin(), z.end());
  s.worst = z.empty() ? kInfinity : *std::max_element(z.begin(), z.end());
  s.median = z.empty() ? kInfinity : median_of(z);
  s.median_iterations_to_1pct = to_1pct.empty() ? 0 : median_of(to_1pct);
  s.median_seconds = median_of(seconds);
  s.median_evaluations = median_of(evaluations);
  // A run shorter than the longest (it stopped early) keeps its last value; one without any
  // history counts as infinite.
  for (std::size_t k = 0; k < length; ++k) {
    std::vector<double> column;
    for (const auto& r : runs) {
      static const std::vector<double> none;
      const auto& h = r.history ? *r.history : none;
      column.push_back(k < h.size() ? h[k] : (h.empty() ? kInfinity : h.back()));
    }
    s.median_history.push_back(median_of(column));
  }
  return s;
}

}  // namespace sprout
