#include "sprout/pipeline/waypoint_polish.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "sprout/base/parallel_for.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"

namespace sprout {
namespace {

// The relocated waypoint goes this far along its new segment: close enough to the segment's
// first end to cost little where the cost reads the ground or the threats at the nodes, far
// enough that the short segment keeps a direction (SPSO's J4 reads an angle off it).
constexpr double kRelocationFraction = 0.01;
// Coordinate steps, as fractions of the mean segment: the first step, the first step of the
// searches after a relocation, and the smallest.
constexpr double kFirstStep = 1.0 / 20, kRoundStep = 1.0 / 40, kSmallestStep = 1.0 / 1280;
// The evaluations each compass search may spend, at most: the relocations, which change the
// path's structure, get the rest of the budget. On SPSO's benchmark 150 gave lower costs than
// 300 for the same total (docs/comparison.md).
constexpr std::size_t kSearchEvaluations = 150;

// Control points for waypoints: the clamped B-spline's collocation matrix (as many control points
// as waypoints) solved, so that the spline's samples are the waypoints, to rounding.
class WaypointControls {
 public:
  explicit WaypointControls(const BSplineBasis& basis) : lu_(basis.dense()) {}
  bool invertible() const { return lu_.isInvertible(); }
  Waypoints controls(const Waypoints& w) const {
    Eigen::MatrixXd rhs(static_cast<Eigen::Index>(w.size()), 3);
    for (std::size_t i = 0; i < w.size(); ++i) rhs.row(static_cast<Eigen::Index>(i)) = w[i];
    const Eigen::MatrixXd c = lu_.solve(rhs);
    Waypoints out(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) out[i] = c.row(static_cast<Eigen::Index>(i));
    out.front() = w.front();  // clamped: the spline starts and ends there
    out.back() = w.back();
    return out;
  }

 private:
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
};

class Polisher {
 public:
  Polisher(const Problem& problem, const BSplineBasis& basis, const WaypointControls& controls,
           std::size_t max_evaluations, double seconds, std::size_t threads,
           const RunControl* control)
      : problem_(problem),
        basis_(basis),
        controls_(controls),
        max_(max_evaluations),
        seconds_(seconds),
        threads_(threads),
        control_(control),
        started_(std::chrono::steady_clock::now()) {}

  // Z of the spline through w: what the pipeline's candidate would score (+inf: infeasible).
  double score(const Waypoints& w) const {
    return problem_.objective->total(basis_.evaluate(controls_.controls(w)));
  }

  // Scores moves 0..count-1 (make(i) builds move i), on up to `threads` threads at once; keeps
  // the cheapest if it lowers z.
  bool best_of(std::size_t count, std::size_t threads,
               const std::function<Waypoints(std::size_t)>& make) {
    std::vector<double> z(count, std::numeric_limits<double>::infinity());
    parallel_for(count, worker_count(threads, count),
                 [&](std::size_t i) { z[i] = score(make(i)); });
    evaluations_ += count;
    const auto best = std::min_element(z.begin(), z.end());  // the earliest of equal ones
    if (!(*best < z_)) return false;
    w_ = make(static_cast<std::size_t>(best - z.begin()));
    z_ = *best;
    ++moves_;
    return true;
  }

  // Compass search from `first` (fraction of the mean segment): each waypoint in turn takes the
  // best of its six steps when it lowers Z; a sweep that keeps nothing halves the step.
  void coordinate_search(double first, std::size_t budget) {
    const std::size_t until = std::min(max_, evaluations_ + budget);
    const std::size_t n = w_.size();
    for (double h = first * mean_segment(); h >= kSmallestStep * mean_segment() && !spent(until);
         h *= 0.5) {
      bool kept = true;
      while (kept && !spent(until)) {
        kept = false;
        for (std::size_t i = 1; i + 1 < n && !spent(until); ++i) {
          // On the calling thread: six moves are too few to pay for starting threads, which
          // on a loaded machine can wait a time slice each (the polish took 190-290 ms instead
          // of 30-50 ms so).
          kept |= best_of(6, 1, [&](std::size_t move) {
            Waypoints t = w_;
            t[i][static_cast<int>(move / 2)] += (move % 2 == 0 ? h : -h);
            return t;
          });
        }
      }
    }
  }

  // Every interior waypoint k taken out and put back on every segment j of what remains.
  bool relocation() {
    const std::size_t n = w_.size(), interior = n - 2, segments = n - 2;
    return best_of(interior * segments, threads_, [&](std::size_t move) {
      const std::size_t k = 1 + move / segments, j = move % segments;
      Waypoints rest;
      rest.reserve(n);
      for (std::size_t i = 0; i < n; ++i) {
        if (i != k) rest.push_back(w_[i]);
      }
      Waypoints t(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(j) + 1);
      t.push_back(rest[j] + kRelocationFraction * (rest[j + 1] - rest[j]));
      t.insert(t.end(), rest.begin() + static_cast<std::ptrdiff_t>(j) + 1, rest.end());
      return t;
    });
  }

  void run(const Waypoints& start, double z) {
    w_ = start;
    z_ = z;
    coordinate_search(kFirstStep, kSearchEvaluations);
    while (!spent(max_) && relocation()) coordinate_search(kRoundStep, kSearchEvaluations);
  }

  const Waypoints& waypoints() const { return w_; }
  std::size_t evaluations() const { return evaluations_; }
  std::size_t moves() const { return moves_; }

 private:
  bool spent(std::size_t until) const {
    if (evaluations_ >= until || stop_requested(control_)) return true;
    return seconds_ > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() >=
               seconds_;
  }
  double mean_segment() const {
    double length = 0;
    for (std::size_t i = 0; i + 1 < w_.size(); ++i) length += (w_[i + 1] - w_[i]).norm();
    return length / static_cast<double>(w_.size() - 1);
  }

  const Problem& problem_;
  const BSplineBasis& basis_;
  const WaypointControls& controls_;
  std::size_t max_;
  double seconds_;
  std::size_t threads_;
  const RunControl* control_;
  std::chrono::steady_clock::time_point started_;
  Waypoints w_;
  double z_ = 0;
  std::size_t evaluations_ = 0, moves_ = 0;
};

}  // namespace

PolishResult polish_waypoints(const Problem& problem, const Candidate& path,
                              std::size_t max_evaluations, double seconds, std::size_t threads,
                              const RunControl* control) {
  PolishResult out{path, path.evaluation.total, 0, 0, {}};
  if (max_evaluations == 0) {
    out.skipped = "no evaluations asked for";
    return out;
  }
  if (!path.evaluation.feasible) {
    out.skipped = "the path is not feasible";
    return out;
  }
  const std::size_t m = path.control_points.size(), n = path.path.size();
  if (m != n || n < 3) {
    out.skipped = "it moves waypoints, which needs as many control points as waypoints (" +
                  std::to_string(m) + " for " + std::to_string(n) + ")";
    return out;
  }
  const BSplineBasis basis(m, problem.spline.degree, n);
  const WaypointControls controls(basis);
  if (!controls.invertible()) {
    out.skipped = "the spline's collocation matrix is singular";
    return out;
  }
  Polisher polisher(problem, basis, controls, max_evaluations, seconds, threads, control);
  polisher.run(path.path, path.evaluation.total);
  out.evaluations = polisher.evaluations();
  out.moves = polisher.moves();
  if (out.moves > 0) {
    Candidate& c = out.candidate;
    c.control_points = controls.controls(polisher.waypoints());
    c.control_points.front() = path.control_points.front();  // exactly the start and the target
    c.control_points.back() = path.control_points.back();
    c.path = basis.evaluate(c.control_points);
    c.evaluation = problem.objective->evaluate(c.path);
    c.route = route_of(problem.scenario(), c.path);
    // evaluate() is the same exact model as total(), so it is feasible and cheaper; a cost term
    // that is not deterministic would break that, and then the input stands.
    if (!c.evaluation.feasible || !(c.evaluation.total < path.evaluation.total)) {
      out.candidate = path;
      out.moves = 0;
    }
  }
  return out;
}

}  // namespace sprout
