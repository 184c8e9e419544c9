#pragma once
// The bookkeeping every seeder shares: the budget (iterations, evaluations, wall time), exact
// scoring of candidate paths, the pool of routes (the best candidate of each of up to k routes,
// route.hpp), and the history. Every candidate it keeps is a spline whose samples are its path.
#include <chrono>

#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout {

// What orders the pool: the exact Z (every sprout seeder), or the path length alone (the original
// PGPP, which has no multi-objective function; its history then follows the Z of the shortest
// path, which need not fall monotonically).
enum class Ranking { cost, length };

class SeedRecorder {
 public:
  SeedRecorder(const Problem& problem, const SeedRequest& request, Ranking ranking = Ranking::cost);

  // True while another iteration may start.
  bool may_continue();
  // True once the time budget is spent or a stop is requested: for work inside an iteration
  // that may take long (a growth run on a large scene). Thread-safe; may_continue() then ends
  // the seeding and says why.
  bool out_of_time() const;
  // Call once per completed iteration: appends the best Z so far to the history.
  void end_iteration();

  // Scores a candidate given as B-spline control points (the problem's degree, any number of
  // them, start and target pinned): samples it, evaluates it exactly (one evaluation), and
  // offers it to the pool. Returns Z.
  double offer_controls(const Waypoints& control_points);
  // Scores a candidate given as a path of exactly evaluation.samples waypoints. The candidate is
  // the spline fitted to it (fit_to_samples) with SplineSpec's control points, doubled while the
  // fit's exact Z strays more than kFitTolerance from the path's or the fit is infeasible where
  // the path is feasible, up to one control point per waypoint, where the spline interpolates
  // the path. An evaluation for the path and one per fit. Returns the candidate's Z.
  double offer_path(const Waypoints& path);
  static constexpr double kFitTolerance = 0.005;
  // An exact evaluation a seeder makes for its own search (counted against the budget).
  Evaluation evaluate(const Waypoints& path);

  double best() const;  // Z of the pool's first candidate, +inf if none
  // The pool as it stands: the best candidate of each route seen, best first.
  const std::vector<Candidate>& pool() const { return pool_; }
  std::size_t evaluations() const { return evaluations_; }
  std::size_t iteration() const { return iterations_ + 1; }  // the one now running, 1-based
  // Iterations the budget still allows (other limits may end the seeding sooner).
  std::size_t iterations_left() const;
  const Problem& problem() const { return problem_; }

  SeedResult finish();

 private:
  Candidate spline_candidate(const Waypoints& control_points);
  void offer(Candidate candidate);
  void sort_pool();
  double elapsed() const;

  const Problem& problem_;
  SeedRequest request_;
  BSplineBasis basis_;  // SplineSpec's map to N waypoints, built once
  std::chrono::steady_clock::time_point started_;
  std::size_t iterations_ = 0, evaluations_ = 0;
  std::string stop_reason_ = "iterations";
  Ranking ranking_;
  std::size_t infeasible_offers_ = 0;
  std::vector<Candidate> pool_;
  std::vector<Candidate> least_infeasible_;
  double least_penalty_ = 0;
  std::vector<double> history_;
};

}  // namespace sprout
