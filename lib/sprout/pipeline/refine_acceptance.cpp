#include "sprout/pipeline/refine_acceptance.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sprout/base/input_error.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"

namespace sprout {
namespace {

bool all_finite(const Waypoints& controls) {
  return std::all_of(controls.begin(), controls.end(), [](const Vec3& p) { return p.allFinite(); });
}

// Why a proposed point cannot be a path of this problem at all (empty when it can), in the
// report's words: "the solver returned ...".
std::string unusable(const Problem& problem, const Waypoints& controls) {
  const Scenario& s = problem.scenario();
  const int degree = problem.spline.degree;
  if (controls.size() < 2 || controls.size() < static_cast<std::size_t>(degree) + 1) {
    return std::to_string(controls.size()) + " control points, too few for a degree-" +
           std::to_string(degree) + " B-spline";
  }
  if (!all_finite(controls)) return "non-finite control points";
  // A refiner moves the interior control points only: a cheaper path that starts or ends
  // elsewhere is not a path of this mission.
  if (controls.front() != s.start || controls.back() != s.target) {
    return "control points that move the start or the target";
  }
  return {};
}

// The seed with the proposed control points, its path sampled as the seed's and scored exactly.
Candidate scored(const Problem& problem, const Candidate& seed, const Waypoints& controls) {
  const Scenario& s = problem.scenario();
  Candidate c = seed;
  c.control_points = controls;
  c.path =
      BSplineBasis(controls.size(), problem.spline.degree, s.evaluation.samples).evaluate(controls);
  c.evaluation = problem.objective->evaluate(c.path);
  return c;
}

// The verdict on `proposal` and the candidate to keep; sets report.after/accepted/route_after.
// `note` names the point taken when it is not the solver's own answer.
Candidate judge(const Problem& problem, const Candidate& seed, const RefineProposal& proposal,
                RefineReport& report, std::string& verdict, std::string& note) {
  const auto& points = proposal.points;
  if (points.empty()) {
    verdict =
        proposal.message.empty() ? "the solver returned no usable point; seed kept" : "seed kept";
    return seed;
  }
  // The solver's own answer is scored even when another point wins: the note says why it lost,
  // and when no point is feasible the verdict says why it was refused.
  const std::string first_unusable = unusable(problem, points.front().control_points);
  std::optional<Candidate> first, best;
  std::size_t taken = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool usable =
        i == 0 ? first_unusable.empty() : unusable(problem, points[i].control_points).empty();
    if (!usable) continue;
    Candidate c = scored(problem, seed, points[i].control_points);
    if (c.evaluation.feasible && (!best || c.evaluation.total < best->evaluation.total)) {
      best = c;
      taken = i;
    }
    if (i == 0) first = std::move(c);
  }
  if (!best) {
    verdict = !first_unusable.empty() ? "the solver returned " + first_unusable + "; seed kept"
                                      : "the refined path is infeasible (" +
                                            first_infeasibility(first->evaluation) + "); seed kept";
    return seed;
  }
  if (taken != 0 && !points[taken].name.empty() && !points.front().name.empty()) {
    note = points[taken].name + ", not " + points.front().name + ", which is " +
           (first ? (std::isfinite(first->evaluation.total) ? "costlier" : "infeasible")
            : all_finite(points.front().control_points) ? "unusable"
                                                        : "not finite");
  }
  if (!(best->evaluation.total < seed.evaluation.total)) {
    verdict = "the refined path is not cheaper by exact Z; seed kept";
    return seed;
  }
  report.after = best->evaluation.total;
  report.accepted = true;
  best->route = route_of(problem.scenario(), best->path);
  report.route_after = best->route;
  verdict = "accepted";
  return *std::move(best);
}

}  // namespace

Candidate accept_proposal(const Problem& problem, const Candidate& seed,
                          const RefineProposal& proposal, RefineReport& report) {
  report.before = report.after = seed.evaluation.total;
  report.accepted = false;
  report.route_before = report.route_after = seed.route;
  report.status = proposal.status;
  report.iterations = proposal.iterations;
  report.evaluations = proposal.evaluations;
  std::string verdict, note;
  Candidate kept = seed;
  try {
    kept = judge(problem, seed, proposal, report, verdict, note);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // the exact objective itself threw
    report.status = "failure";
    report.accepted = false;
    report.after = seed.evaluation.total;
    report.route_after = seed.route;
    verdict = std::string("the exact evaluation threw: ") + e.what() + "; seed kept";
    note.clear();
    kept = seed;
  }
  report.message = (proposal.message.empty() ? "" : proposal.message + "; ") + verdict +
                   (note.empty() ? "" : " (" + note + ")");
  return kept;
}

void rank_candidates(std::vector<Candidate>& candidates) {
  std::stable_sort(
      candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.evaluation.total < b.evaluation.total;  // +inf (infeasible) sorts last
      });
}

}  // namespace sprout
