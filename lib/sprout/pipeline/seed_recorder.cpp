#include "sprout/pipeline/seed_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sprout/base/constants.hpp"
#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"

namespace sprout {
namespace {

double rank_key(const Candidate& c, Ranking ranking) {
  return ranking == Ranking::cost ? c.evaluation.total : c.evaluation.term("length");
}

}  // namespace

std::size_t SeedResult::iterations_to_within(double tolerance) const {
  if (!found()) return 0;
  return history_iterations_to_within(history, tolerance);
}

std::size_t history_iterations_to_within(const std::vector<double>& history, double tolerance) {
  if (history.empty()) return 0;
  // The first iteration from which the history stays within the tolerance of its final value:
  // for a history that only falls, the first one within it; for one that wanders (a pool not
  // ranked by Z), the point after its last excursion.
  const double final_best = history.back();
  std::size_t settled = history.size();
  while (settled > 0 &&
         std::fabs(history[settled - 1] - final_best) <= tolerance * std::fabs(final_best)) {
    --settled;
  }
  return settled + 1;
}

SeedRecorder::SeedRecorder(const Problem& problem, const SeedRequest& request, Ranking ranking)
    : problem_(problem),
      request_(request),
      basis_(problem.spline.control_points, problem.spline.degree,
             problem.scenario().evaluation.samples),
      started_(std::chrono::steady_clock::now()),
      ranking_(ranking) {}

double SeedRecorder::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

bool SeedRecorder::may_continue() {
  const Budget& b = request_.budget;
  if (iterations_ >= b.iterations) {
    stop_reason_ = "iterations";
    return false;
  }
  if (b.evaluations > 0 && evaluations_ >= b.evaluations) {
    stop_reason_ = "evaluations";
    return false;
  }
  if (b.seconds > 0 && elapsed() >= b.seconds) {
    stop_reason_ = "time";
    return false;
  }
  if (stop_requested(request_.control)) {
    stop_reason_ = "interrupted";
    return false;
  }
  return true;
}

bool SeedRecorder::out_of_time() const {
  const double seconds = request_.budget.seconds;
  return (seconds > 0 && elapsed() >= seconds) || stop_requested(request_.control);
}

std::size_t SeedRecorder::iterations_left() const {
  const std::size_t cap = request_.budget.iterations;
  return iterations_ < cap ? cap - iterations_ : 0;
}

void SeedRecorder::end_iteration() {
  ++iterations_;
  history_.push_back(best());
  report_stage(request_.control, "seed", iterations_, request_.budget.iterations, best());
}

double SeedRecorder::best() const {
  return pool_.empty() ? kInfinity : pool_.front().evaluation.total;
}

Evaluation SeedRecorder::evaluate(const Waypoints& path) {
  ++evaluations_;
  return problem_.objective->evaluate(path);
}

Candidate SeedRecorder::spline_candidate(const Waypoints& control_points) {
  Candidate c;
  c.control_points = control_points;
  c.path = control_points.size() == basis_.control_points()
               ? basis_.evaluate(control_points)
               : BSplineBasis(control_points.size(), problem_.spline.degree,
                              problem_.scenario().evaluation.samples)
                     .evaluate(control_points);
  c.evaluation = evaluate(c.path);
  c.iteration = iteration();
  return c;
}

double SeedRecorder::offer_controls(const Waypoints& control_points) {
  Candidate c = spline_candidate(control_points);
  const double z = c.evaluation.total;
  offer(std::move(c));
  return z;
}

double SeedRecorder::offer_path(const Waypoints& path) {
  const Evaluation original = evaluate(path);
  const std::size_t n = path.size();
  const int degree = problem_.spline.degree;
  const std::size_t least = static_cast<std::size_t>(degree) + 1;
  // Too few waypoints for a spline of this degree: the polyline is scored as it is, and a
  // refiner cannot start from it (it has no control points to move).
  if (n < least) {
    Candidate c;
    c.path = path;
    c.evaluation = original;
    c.iteration = iteration();
    offer(std::move(c));
    return original.total;
  }
  for (std::size_t m = std::clamp(problem_.spline.control_points, least, n);;
       m = std::min(2 * m, n)) {
    Candidate c = spline_candidate(fit_to_samples(path, m, degree));
    const bool faithful = !original.feasible || (c.evaluation.feasible &&
                                                 std::fabs(c.evaluation.total - original.total) <=
                                                     kFitTolerance * std::fabs(original.total));
    if (faithful || m == n) {
      const double z = c.evaluation.total;
      offer(std::move(c));
      return z;
    }
  }
}

void SeedRecorder::sort_pool() {
  // Ties (equal keys) go by route, so that the order does not depend on the order of offers.
  std::stable_sort(pool_.begin(), pool_.end(), [&](const Candidate& x, const Candidate& y) {
    const double kx = rank_key(x, ranking_), ky = rank_key(y, ranking_);
    if (kx != ky) return kx < ky;
    return x.route < y.route;
  });
}

// Keeps the best feasible candidate of each route, at most k routes: a newcomer on a route the
// pool holds replaces that route's candidate only when better; a new route joins when the pool
// has room or it beats the pool's worst.
void SeedRecorder::offer(Candidate c) {
  if (!c.evaluation.feasible) {
    ++infeasible_offers_;
    if (!pool_.empty()) return;
    const double penalty = feasibility_penalty(problem_.scenario(), c.path, nullptr);
    if (least_infeasible_.empty() || penalty < least_penalty_) {
      least_penalty_ = penalty;
      c.route = route_of(problem_.scenario(), c.path);
      least_infeasible_.assign(1, std::move(c));
    }
    return;
  }
  least_infeasible_.clear();
  c.route = route_of(problem_.scenario(), c.path);
  for (auto& member : pool_) {
    if (member.route != c.route) continue;
    if (rank_key(c, ranking_) < rank_key(member, ranking_)) {
      member = std::move(c);
      sort_pool();
    }
    return;
  }
  pool_.push_back(std::move(c));
  sort_pool();
  if (pool_.size() > std::max<std::size_t>(1, request_.candidates)) pool_.pop_back();
}

SeedResult SeedRecorder::finish() {
  SeedResult r;
  r.candidates = std::move(pool_);
  r.best_infeasible = std::move(least_infeasible_);
  r.history = std::move(history_);
  r.iterations = iterations_;
  r.evaluations = evaluations_;
  r.seconds = elapsed();
  r.stop_reason = stop_reason_;
  r.infeasible_offers = infeasible_offers_;
  return r;
}

}  // namespace sprout
