#include "sprout/seed_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sprout/bspline.hpp"
#include "sprout/constants.hpp"
#include "sprout/feasibility_penalty.hpp"

namespace sprout {
namespace {

double rank_key(const Candidate& c, Ranking ranking) {
  return ranking == Ranking::cost ? c.evaluation.total : c.evaluation.term("length");
}

}  // namespace

double mean_waypoint_distance(const Waypoints& a, const Waypoints& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0) return 0;
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) total += (a[i] - b[i]).norm();
  return total / static_cast<double>(n);
}

std::size_t SeedResult::iterations_to_within(double tolerance) const {
  if (!found() || history.empty()) return 0;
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
      ranking_(ranking) {
  // Two candidates count as the same path when their waypoints lie, on average, closer than the
  // smallest hard radius (or 2 % of the start-target distance without threats): a path on the
  // other side of a threat is always further away than that.
  const Scenario& s = problem.scenario();
  double smallest = kInfinity;
  for (const auto& z : s.zones) smallest = std::min(smallest, z.radii.hard);
  distinct_distance_ = std::isfinite(smallest) ? smallest : 0.02 * (s.target - s.start).norm();
}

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
  return true;
}

void SeedRecorder::end_iteration() {
  ++iterations_;
  history_.push_back(best());
}

double SeedRecorder::best() const {
  return pool_.empty() ? kInfinity : pool_.front().evaluation.total;
}

Evaluation SeedRecorder::evaluate(const Waypoints& path) {
  ++evaluations_;
  return problem_.objective->evaluate(path);
}

double SeedRecorder::offer_controls(const Waypoints& control_points) {
  const Scenario& s = problem_.scenario();
  Candidate c;
  c.control_points = control_points;
  c.path = control_points.size() == basis_.control_points()
               ? basis_.evaluate(control_points)
               : BSplineBasis(control_points.size(), problem_.spline.degree, s.evaluation.samples)
                     .evaluate(control_points);
  c.evaluation = evaluate(c.path);
  c.iteration = iteration();
  const double z = c.evaluation.total;
  offer(std::move(c));
  return z;
}

double SeedRecorder::offer_path(const Waypoints& path) {
  Candidate c;
  c.path = path;
  c.control_points =
      fit_control_points(path, problem_.spline.control_points, problem_.spline.degree);
  c.evaluation = evaluate(c.path);
  c.iteration = iteration();
  const double z = c.evaluation.total;
  offer(std::move(c));
  return z;
}

bool SeedRecorder::distinct(const Waypoints& a, const Waypoints& b) const {
  return mean_waypoint_distance(a, b) >= distinct_distance_;
}

void SeedRecorder::sort_pool() {
  std::stable_sort(pool_.begin(), pool_.end(), [&](const Candidate& x, const Candidate& y) {
    return rank_key(x, ranking_) < rank_key(y, ranking_);
  });
}

// Keeps the k best feasible candidates, pairwise distinct: a newcomer close to a pool member
// replaces it only when better; otherwise it is dropped.
void SeedRecorder::offer(Candidate c) {
  if (!c.evaluation.feasible) {
    ++infeasible_offers_;
    if (!pool_.empty()) return;
    const double penalty = feasibility_penalty(problem_.scenario(), c.path, nullptr);
    if (least_infeasible_.empty() || penalty < least_penalty_) {
      least_penalty_ = penalty;
      least_infeasible_.assign(1, std::move(c));
    }
    return;
  }
  least_infeasible_.clear();
  for (auto& member : pool_) {
    if (distinct(member.path, c.path)) continue;
    if (rank_key(c, ranking_) < rank_key(member, ranking_)) member = std::move(c);
    sort_pool();
    // A replacement may now sit close to another member; keep the better of such pairs.
    for (std::size_t i = 0; i < pool_.size(); ++i) {
      for (std::size_t j = i + 1; j < pool_.size();) {
        if (!distinct(pool_[i].path, pool_[j].path)) {
          pool_.erase(pool_.begin() + static_cast<long>(j));
        } else {
          ++j;
        }
      }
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
