#pragma once
// The bookkeeping every seeder shares: the budget (iterations, evaluations, wall time), exact
// scoring of candidate paths, the pool of the k best distinct candidates, and the history.
#include <chrono>

#include "sprout/bspline.hpp"
#include "sprout/seeder.hpp"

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
  // Call once per completed iteration: appends the best Z so far to the history.
  void end_iteration();

  // Scores a candidate given as B-spline control points (SplineSpec, start and target pinned):
  // samples it, evaluates it exactly (one evaluation), and offers it to the pool. Returns Z.
  double offer_controls(const Waypoints& control_points);
  // Scores a candidate given as a path of exactly evaluation.samples waypoints; its control points
  // are fitted to it (least squares, pinned ends). Returns Z.
  double offer_path(const Waypoints& path);
  // An exact evaluation a seeder makes for its own search (counted against the budget).
  Evaluation evaluate(const Waypoints& path);

  double best() const;  // Z of the pool's first candidate, +inf if none
  std::size_t evaluations() const { return evaluations_; }
  std::size_t iteration() const { return iterations_ + 1; }  // the one now running, 1-based
  const Problem& problem() const { return problem_; }

  SeedResult finish();

 private:
  void offer(Candidate candidate);
  void sort_pool();
  bool distinct(const Waypoints& a, const Waypoints& b) const;
  double elapsed() const;

  const Problem& problem_;
  SeedRequest request_;
  BSplineBasis basis_;  // SplineSpec's map to N waypoints, built once
  std::chrono::steady_clock::time_point started_;
  std::size_t iterations_ = 0, evaluations_ = 0;
  std::string stop_reason_ = "iterations";
  double distinct_distance_;
  Ranking ranking_;
  std::size_t infeasible_offers_ = 0;
  std::vector<Candidate> pool_;
  std::vector<Candidate> least_infeasible_;
  double least_penalty_ = 0;
  std::vector<double> history_;
};

// Mean distance between corresponding waypoints of two paths of equal length.
double mean_waypoint_distance(const Waypoints& a, const Waypoints& b);

}  // namespace sprout
