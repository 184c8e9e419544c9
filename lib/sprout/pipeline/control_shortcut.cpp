#include "sprout/pipeline/control_shortcut.hpp"

#include <chrono>

#include "sprout/base/parallel_for.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"

namespace sprout {
namespace {

// The control points strictly between i and j put on the segment from i to j, evenly spaced.
Waypoints straightened(const Waypoints& controls, std::size_t i, std::size_t j) {
  Waypoints out = controls;
  for (std::size_t k = i + 1; k < j; ++k) {
    const double u = static_cast<double>(k - i) / static_cast<double>(j - i);
    out[k] = controls[i] + u * (controls[j] - controls[i]);
  }
  return out;
}

}  // namespace

ShortcutResult shortcut_control_points(const Problem& problem, const Candidate& seed,
                                       std::size_t max_evaluations, double seconds,
                                       const RunControl* control) {
  ShortcutResult out{seed, 0, 0};
  const std::size_t m = seed.control_points.size();
  if (!seed.evaluation.feasible || m < 3) return out;
  const auto started = std::chrono::steady_clock::now();
  const auto out_of_budget = [&] {
    if (out.evaluations >= max_evaluations || stop_requested(control)) return true;
    return seconds > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >=
               seconds;
  };
  const Scenario& s = problem.scenario();
  const BSplineBasis basis(m, problem.spline.degree, s.evaluation.samples);
  Waypoints best = seed.control_points;
  double best_total = seed.evaluation.total;
  bool kept_one = true;
  while (kept_one && !out_of_budget()) {
    kept_one = false;
    // Longest spans first: one long shortcut that holds removes more than the short ones in it.
    for (std::size_t span = m - 1; span >= 2 && !out_of_budget(); --span) {
      for (std::size_t i = 0; i + span < m && !out_of_budget(); ++i) {
        Waypoints trial = straightened(best, i, i + span);
        ++out.evaluations;
        const double total = problem.objective->total(basis.evaluate(trial));  // +inf: infeasible
        if (total < best_total) {
          best = std::move(trial);
          best_total = total;
          ++out.shortcuts;
          kept_one = true;
        }
      }
    }
  }
  if (out.shortcuts > 0) {
    out.candidate.control_points = best;
    out.candidate.path = basis.evaluate(best);
    out.candidate.evaluation = problem.objective->evaluate(out.candidate.path);
    out.candidate.route = route_of(s, out.candidate.path);
  }
  return out;
}

ShortcutStage shortcut_candidates(const Problem& problem, const std::vector<Candidate>& seeds,
                                  std::size_t max_evaluations_each, double seconds_each,
                                  std::size_t threads, const RunControl* control) {
  std::vector<ShortcutResult> each(seeds.size());  // written by index: no two threads share one
  parallel_for(seeds.size(), worker_count(threads, seeds.size()), [&](std::size_t i) {
    each[i] =
        shortcut_control_points(problem, seeds[i], max_evaluations_each, seconds_each, control);
  });
  ShortcutStage out;
  for (auto& r : each) {
    out.candidates.push_back(std::move(r.candidate));
    out.evaluations += r.evaluations;
    out.shortcuts += r.shortcuts;
  }
  return out;
}

}  // namespace sprout
