#pragma once
// The seeder conformance battery as functions: each takes what a seeder returned (or the seeder
// itself) and gives a verdict, empty when the property holds, else what is wrong. The
// conformance suite runs them on every registered seeder (test_seeder_conformance.cpp) and on
// deliberately broken ones (test_seeder_verdicts.cpp), which each must fail at least one.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout::test {

// How many candidates the battery asks for (SeedRequest::candidates).
constexpr std::size_t kSeederVerdictCandidates = 5;

inline SeedResult seed_for_verdict(const Seeder& seeder, const Problem& problem, std::uint64_t seed,
                                   Budget budget) {
  return seeder.seed(problem, SeedRequest{seed, budget, kSeederVerdictCandidates});
}

// Some candidate, feasible, of finite Z.
inline std::string seeder_found_verdict(const SeedResult& r) {
  if (!r.found()) return "no candidate";
  const Evaluation& e = r.candidates.front().evaluation;
  if (!e.feasible || !std::isfinite(e.total)) return "the best candidate is not feasible";
  return {};
}

// N waypoints from start to target, control points pinned, and each candidate's evaluation the
// exact one of its path (1e-9 relative: both are the same computation, cost-model spec).
inline std::string seeder_paths_verdict(const Problem& problem, const SeedResult& r) {
  const Scenario& s = problem.scenario();
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const Candidate& c = r.candidates[i];
    std::ostringstream why;
    why << "candidate " << i << ": ";
    if (c.path.size() != s.evaluation.samples) return why.str() + "wrong number of waypoints";
    if (c.path.front() != s.start || (c.path.back() - s.target).norm() >= 1e-9)
      return why.str() + "path not from start to target";
    if (c.control_points.size() < problem.spline.control_points) return why.str() + "too few";
    if ((c.control_points.front() - s.start).norm() >= 1e-9 ||
        (c.control_points.back() - s.target).norm() >= 1e-9)
      return why.str() + "control points not pinned";
    const double exact = problem.objective->evaluate(c.path).total;
    if (!(std::fabs(exact - c.evaluation.total) <= 1e-9 * std::fabs(exact)))
      return why.str() + "evaluation is not its path's exact Z";
  }
  return {};
}

// Each candidate's control points, sampled, give its path (1e-9 m) and so its Z: a refiner
// starts from the control points, and must start from the path the seeder ranked.
inline std::string seeder_control_points_verdict(const Problem& problem, const SeedResult& r) {
  const Scenario& s = problem.scenario();
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const Candidate& c = r.candidates[i];
    const Waypoints sampled =
        BSplineBasis(c.control_points.size(), problem.spline.degree, s.evaluation.samples)
            .evaluate(c.control_points);
    double deviation = 0;
    for (std::size_t j = 0; j < sampled.size() && j < c.path.size(); ++j) {
      deviation = std::max(deviation, (sampled[j] - c.path[j]).norm());
    }
    if (sampled.size() != c.path.size() || deviation >= 1e-9) {
      return "candidate " + std::to_string(i) + ": its control points give another path (" +
             std::to_string(deviation) + " m away)";
    }
  }
  return {};
}

// At most k candidates, feasible, best first, each on a route of its own (the pool's rule,
// routes.md): a duplicate shares its route with another.
inline std::string seeder_routes_verdict(const Problem& problem, const SeedResult& r) {
  if (r.candidates.size() > kSeederVerdictCandidates) return "more candidates than asked for";
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const Candidate& c = r.candidates[i];
    if (!c.evaluation.feasible) return "candidate " + std::to_string(i) + " is infeasible";
    if (c.route != route_of(problem.scenario(), c.path))
      return "candidate " + std::to_string(i) + ": its route is not its path's";
    if (i > 0 && c.evaluation.total < r.candidates[i - 1].evaluation.total)
      return "candidates not ranked best first";
    for (std::size_t j = i + 1; j < r.candidates.size(); ++j) {
      if (c.route == r.candidates[j].route)
        return "candidates " + std::to_string(i) + " and " + std::to_string(j) + " share a route";
    }
  }
  return {};
}

// One history entry per iteration, each the best Z so far: never rising, ending at the best
// candidate, and no candidate cheaper than the history says at the iteration that found it.
inline std::string seeder_history_verdict(const SeedResult& r, std::size_t iterations) {
  if (r.iterations != iterations || r.history.size() != iterations)
    return "history does not have one entry per iteration";
  for (std::size_t i = 1; i < r.history.size(); ++i) {
    if (r.history[i] > r.history[i - 1]) return "history rises at " + std::to_string(i);
  }
  if (!r.found()) return {};
  if (r.history.back() != r.candidates.front().evaluation.total)
    return "history does not end at the best";
  for (const Candidate& c : r.candidates) {
    if (c.iteration < 1 || c.iteration > iterations) return "a candidate's iteration is off";
    if (c.evaluation.total < r.history[c.iteration - 1])
      return "a candidate beats the history of its own iteration";
  }
  return {};
}

// Deterministic in the seed: `first` again with seed 7, another best path with seed 8.
inline std::string seeder_seed_verdict(const Seeder& seeder, const Problem& problem,
                                       const SeedResult& first, Budget budget) {
  const SeedResult again = seed_for_verdict(seeder, problem, 7, budget);
  if (again.candidates.size() != first.candidates.size()) return "seed 7 twice: other candidates";
  for (std::size_t i = 0; i < first.candidates.size(); ++i) {
    if (again.candidates[i].path != first.candidates[i].path) return "seed 7 twice: other paths";
  }
  if (again.history != first.history || again.evaluations != first.evaluations)
    return "seed 7 twice: other history";
  const SeedResult other = seed_for_verdict(seeder, problem, 8, budget);
  if (!other.found()) return "seed 8 found nothing";
  if (first.found() && other.candidates.front().path == first.candidates.front().path)
    return "seeds 7 and 8 give the same best path: the seed is ignored";
  return {};
}

// Stops at an evaluation budget of 40: it may finish the iteration it is in, never start another.
inline std::string seeder_evaluation_budget_verdict(const Seeder& seeder, const Problem& problem) {
  const SeedResult b = seed_for_verdict(seeder, problem, 7, Budget{100000, 40, 0});
  if (b.stop_reason != "evaluations") return "stop reason '" + b.stop_reason + "'";
  if (b.evaluations < 40 || b.iterations == 0) return "stopped before the budget";
  const double per_iteration =
      static_cast<double>(b.evaluations) / static_cast<double>(b.iterations);
  if (static_cast<double>(b.evaluations) >= 40 + per_iteration + 2) return "overran the budget";
  return {};
}

// Stops at a time budget of 0.05 s, long before 10^8 iterations.
inline std::string seeder_time_budget_verdict(const Seeder& seeder, const Problem& problem) {
  const SeedResult b = seed_for_verdict(seeder, problem, 7, Budget{100000000, 0, 0.05});
  if (b.stop_reason != "time") return "stop reason '" + b.stop_reason + "'";
  if (b.iterations >= 100000000) return "ran every iteration";
  return {};
}

}  // namespace sprout::test
