#pragma once
// The pluggable cost term: a small named type with an exact value and a smooth surrogate whose
// gradient it adds into a caller's buffer. The objective is a weighted sum of such terms.
#include <cstddef>
#include <optional>
#include <string>

#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

class CostTerm {
 public:
  virtual ~CostTerm() = default;
  // A short lower-case name; it keys the term's weight and its entry in every report.
  virtual std::string name() const = 0;
  // One line for `sprout list`: what the term measures and which scenario fields tune it.
  virtual std::string description() const { return {}; }
  // The exact, unweighted value of the term for a path of n >= 2 waypoints. +inf makes the path
  // infeasible whatever the term's weight (then infeasibility() says why); NaN, -inf or an
  // exception make it unusable (a fault of the term).
  virtual double value(const Scenario& scenario, const Waypoints& path) const = 0;
  // A smooth approximation of value() for gradient-based refinement; by default value() itself.
  // When grad is not null it has one entry per waypoint, and a term whose has_gradient() is true
  // ADDS its gradient into it (never overwrites). A term without one is never given a grad: the
  // objective differentiates its surrogate by central differences (finite_difference.hpp).
  virtual double surrogate(const Scenario& scenario, const Waypoints& path, Waypoints* grad) const {
    (void)grad;
    return value(scenario, path);
  }
  // Whether surrogate() adds an analytic gradient into grad. False: finite differences.
  virtual bool has_gradient() const { return false; }
  // Why value() is +inf for this path, in one line for the report's `infeasible` list; empty:
  // "the term is infinite". Asked only when value() was +inf.
  virtual std::string infeasibility(const Scenario& scenario, const Waypoints& path) const {
    (void)scenario;
    (void)path;
    return {};
  }
  // An upper bound of value() over every FEASIBLE path of the scenario (its evaluation.samples
  // waypoints inside the box), or none when the term cannot say. pagmo's seeders need one for each
  // term of non-zero weight, to rank every infeasible path above every feasible one
  // (docs/pagmo.md).
  virtual std::optional<double> feasible_bound(const Scenario& scenario) const {
    (void)scenario;
    return std::nullopt;
  }
  // The number of waypoints the term is defined for (SPSO's cost: start, 10 nodes and the end,
  // 12); 0: any. Planning refuses a scenario whose evaluation.samples differs
  // (require_defined_waypoints, objective.hpp), and a path of another length is unusable for it.
  virtual std::size_t defined_waypoints() const { return 0; }
};

// How far the surrogate may round the corners of the exact model, and how hard it pushes back
// from infeasibility. The defaults keep the surrogate within 1 % of Z on feasible paths
// (docs/cost-model.md).
struct SurrogateOptions {
  double abs_smoothing = 0.01;    // m: |dz| becomes sqrt(dz^2 + e^2) - e in Z2 and pitch
  double angle_smoothing = 0.01;  // rad: an angle a becomes sqrt(a^2 + e^2) - e in Z4
  double threat_smoothing = 1.0;  // m: width of the soft edge of each danger zone in Z3
  double penalty_weight = 1.0e3;  // per m^2 of squared violation, integrated along the path
  // Central differences for a term without an analytic gradient (finite_difference.hpp): the
  // step of coordinate x is difference_step * max(1, |x|) m, on up to difference_threads threads
  // (0: one per core).
  double difference_step = 1e-6;
  std::size_t difference_threads = 0;
};

}  // namespace sprout
