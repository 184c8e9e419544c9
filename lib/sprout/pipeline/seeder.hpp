#pragma once
// The seeder interface: a global method that grows or searches candidate paths, ranked by exact Z.
// Every seeder (plant growth, PSO, GWO, RRT, a user's own) answers the same request with the same
// kind of result, so that one harness compares them.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sprout/base/run_control.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/pipeline/named_options.hpp"

namespace sprout {

// How candidate paths are carried: a clamped B-spline with this many control points (the start
// and target pinned), sampled at the scenario's evaluation.samples waypoints.
struct SplineSpec {
  std::size_t control_points = 12;
  int degree = 3;
};

// What a seeder works on.
struct Problem {
  std::shared_ptr<const Objective> objective;
  SplineSpec spline;
  const Scenario& scenario() const { return objective->scenario(); }
};

// Whichever ends first. 0 means "no limit" for evaluations and seconds; iterations always limit.
struct Budget {
  std::size_t iterations = 200;
  std::size_t evaluations = 0;
  double seconds = 0;
};

struct SeedRequest {
  std::uint64_t seed = 1;
  Budget budget;
  std::size_t candidates = 5;  // k: at most this many candidates, each the best of its route
  // Threads the seeder may use (0: one per core). The result never depends on it; a seeder that
  // has no independent work to share out runs on one.
  std::size_t threads = 1;
  // Optional: a stop request ends the seeding at the next iteration, as a spent budget does
  // (stop_reason "interrupted"); each iteration's end is reported to it (stage "seed").
  RunControl* control = nullptr;
};

struct Candidate {
  // The clamped B-spline of the problem's degree that a refiner starts from: any number of
  // control points (SplineSpec's is the least a seeder offers), start and target pinned.
  Waypoints control_points;
  Waypoints path;             // those control points sampled at evaluation.samples waypoints
  Evaluation evaluation;      // exact, of path
  std::string route;          // route_of(scenario, path): how it passes each threat (route.hpp)
  std::size_t iteration = 0;  // the iteration (1-based) that found it
};

struct SeedResult {
  // Feasible candidates, best exact Z first, each on a route of its own (see SeedRecorder).
  std::vector<Candidate> candidates;
  // When no feasible path was found: the least infeasible one seen (for the report), if any.
  std::vector<Candidate> best_infeasible;
  // The exact Z of the first-ranked candidate after each iteration (+inf until one is feasible):
  // the cheapest, or for a seeder that ranks by length (PGPP) the shortest (seed_recorder.hpp).
  std::vector<double> history;
  std::size_t iterations = 0;
  std::size_t evaluations = 0;  // exact evaluations of the objective
  double seconds = 0;
  std::size_t infeasible_offers = 0;  // candidates that scored infeasible by the exact model
  std::string stop_reason;            // "iterations", "evaluations", "time" or "interrupted"
  // The options left at their "derived from the scenario" value (0) and what the seeder derived
  // for this scenario, by option name (for the report: docs/algorithms.md, "Defaults that scale").
  std::vector<std::pair<std::string, double>> derived_options;
  // When nothing reached the target: what to change, in the seeder's words ("try --set step=..."),
  // for the planner's message. Empty when the seeder has no advice.
  std::string advice;
  bool found() const { return !candidates.empty(); }
  // The first iteration (1-based) from which the history stays within `tolerance` (relative) of
  // its final value; 0 when nothing feasible was found.
  std::size_t iterations_to_within(double tolerance) const;
};

// The same for the history alone (a result read back from its JSON): 0 when it is empty.
std::size_t history_iterations_to_within(const std::vector<double>& history, double tolerance);

class Seeder {
 public:
  virtual ~Seeder() = default;
  // Deterministic in (problem, request): the same seed gives the same result. Never throws on a
  // hard but valid scenario: it returns a result without candidates instead.
  virtual SeedResult seed(const Problem& problem, const SeedRequest& request) const = 0;
};

}  // namespace sprout
