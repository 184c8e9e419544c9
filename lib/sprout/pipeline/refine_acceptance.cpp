#include "sprout/pipeline/refine_acceptance.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"

namespace sprout {

Candidate accept_refinement(const Problem& problem, const Candidate& seed,
                            const std::optional<Waypoints>& refined_controls,
                            RefineReport& report) {
  report.before = seed.evaluation.total;
  report.after = seed.evaluation.total;
  report.accepted = false;
  report.route_before = report.route_after = seed.route;
  if (!refined_controls) {
    if (report.message.empty()) report.message = "the solver returned no usable point; seed kept";
    return seed;
  }
  for (const auto& p : *refined_controls) {
    if (!p.allFinite()) {
      report.message = "the solver returned non-finite control points; seed kept";
      return seed;
    }
  }
  const Scenario& s = problem.scenario();
  Candidate refined = seed;
  refined.control_points = *refined_controls;
  refined.path = BSplineBasis(refined_controls->size(), problem.spline.degree, s.evaluation.samples)
                     .evaluate(*refined_controls);
  refined.evaluation = problem.objective->evaluate(refined.path);
  if (!refined.evaluation.feasible) {
    report.message = "the refined path is infeasible (" +
                     (refined.evaluation.safety.violations.empty()
                          ? std::string("non-finite cost")
                          : refined.evaluation.safety.violations.front().message) +
                     "); seed kept";
    return seed;
  }
  if (!(refined.evaluation.total < seed.evaluation.total)) {
    report.message = "the refined path is not cheaper by exact Z; seed kept";
    return seed;
  }
  report.after = refined.evaluation.total;
  report.accepted = true;
  refined.route = route_of(s, refined.path);
  report.route_after = refined.route;
  if (report.message.empty()) report.message = "accepted";
  return refined;
}

void rank_candidates(std::vector<Candidate>& candidates) {
  std::stable_sort(
      candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.evaluation.total < b.evaluation.total;  // +inf (infeasible) sorts last
      });
}

}  // namespace sprout
