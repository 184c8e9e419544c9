#pragma once
// SPSO's cost F (spso_cost.hpp) as a sprout cost term, "spso": the exact F for scoring, with
// SPSO's infinite branches as infeasibility, and the smooth surrogate with its analytic gradient
// (spso_surrogate.hpp) for refinement. docs/embedding.md walks through it.
#include <algorithm>
#include <optional>
#include <string>

#include "sprout/objective/cost_term.hpp"
#include "spso_cost.hpp"
#include "spso_surrogate.hpp"

namespace spso {

class SpsoCost final : public sprout::CostTerm {
 public:
  std::string name() const override { return "spso"; }
  std::string description() const override {
    return "SPSO's cost F = 5 J1 + J2 + 10 J3 + J4 (Phung & Ha 2021), on start + 10 nodes + goal";
  }
  double value(const sprout::Scenario& s, const sprout::Waypoints& p) const override {
    return spso_parts(s, p).total();
  }
  std::string infeasibility(const sprout::Scenario& s, const sprout::Waypoints& p) const override {
    return spso_parts(s, p).infinite;
  }
  double surrogate(const sprout::Scenario& s, const sprout::Waypoints& p,
                   sprout::Waypoints* grad) const override {
    return spso_surrogate(s, p, grad);
  }
  // The surrogate adds its own gradient: refinement needs no finite differences (one surrogate
  // call per gradient instead of 72 on 12 waypoints).
  bool has_gradient() const override { return true; }
  std::size_t defined_waypoints() const override { return kNodes + 2; }
  // Over feasible paths (12 waypoints in the box): J1 <= 11 D, J2 <= 11 (s + D) per threat,
  // J3 <= 10 max(middle, box height), J4 <= 10 (180 + 180).
  std::optional<double> feasible_bound(const sprout::Scenario& s) const override {
    const double segments = kNodes + 1, diagonal = (s.bounds.max - s.bounds.min).norm();
    const double size = s.uav.safe_radius, danger = kDangerPerSize * size;
    const double middle = 0.5 * (s.altitude.min + s.altitude.max);
    const double height = s.bounds.max.z() - s.bounds.min.z();
    const double threats = static_cast<double>(s.threats.size());
    return kWeights[0] * segments * diagonal + kWeights[1] * threats * segments * (size + danger) +
           kWeights[2] * kNodes * std::max(middle, height) + kWeights[3] * kNodes * 360.0;
  }
};

}  // namespace spso
