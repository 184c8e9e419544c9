#pragma once
// The pluggable cost term: a small named type with an exact value and a smooth surrogate whose
// gradient it adds into a caller's buffer. The objective is a weighted sum of such terms.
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
  // The exact, unweighted value of the term for a path of n >= 2 waypoints.
  virtual double value(const Scenario& scenario, const Waypoints& path) const = 0;
  // A smooth approximation of value() for gradient-based refinement. When grad is not null it has
  // one entry per waypoint and the term ADDS its gradient into it (never overwrites).
  virtual double surrogate(const Scenario& scenario, const Waypoints& path,
                           Waypoints* grad) const = 0;
};

// How far the surrogate may round the corners of the exact model, and how hard it pushes back
// from infeasibility. The defaults keep the surrogate within 1 % of Z on feasible paths
// (docs/cost-model.md).
struct SurrogateOptions {
  double abs_smoothing = 0.01;    // m: |dz| becomes sqrt(dz^2 + e^2) - e in Z2 and pitch
  double angle_smoothing = 0.01;  // rad: an angle a becomes sqrt(a^2 + e^2) - e in Z4
  double threat_smoothing = 1.0;  // m: width of the soft edge of each danger zone in Z3
  double penalty_weight = 1.0e3;  // per m^2 of squared violation, integrated along the path
};

}  // namespace sprout
