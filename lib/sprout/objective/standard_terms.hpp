#pragma once
// The paper's four cost terms Z1..Z4 (cost-model §4, paper eqs. 3-11).
#include "sprout/objective/cost_term.hpp"

namespace sprout {

// Z1, eq. 3: the length of the polyline.
class LengthTerm final : public CostTerm {
 public:
  std::string name() const override { return "length"; }
  std::string description() const override { return "Z1 (eq. 3): length of the path, m"; }
  double value(const Scenario& s, const Waypoints& path) const override;
  double surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const override;
  bool has_gradient() const override { return true; }
  std::optional<double> feasible_bound(const Scenario& s) const override;
};

// Z2, eqs. 4-5: h_k times the total climb and descent. (The altitude band of eq. 4 is a
// feasibility constraint, see feasibility.hpp.)
class AltitudeTerm final : public CostTerm {
 public:
  explicit AltitudeTerm(SurrogateOptions options = {}) : options_(options) {}
  std::string name() const override { return "altitude"; }
  std::string description() const override {
    return "Z2 (eqs. 4-5): altitude.cost_per_meter times the total climb and descent";
  }
  double value(const Scenario& s, const Waypoints& path) const override;
  double surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const override;
  bool has_gradient() const override { return true; }
  std::optional<double> feasible_bound(const Scenario& s) const override;

 private:
  SurrogateOptions options_;
};

// Z3, eqs. 6-8: time in each danger zone plus the integral of (L - l) over it.
class ThreatTerm final : public CostTerm {
 public:
  explicit ThreatTerm(SurrogateOptions options = {}) : options_(options) {}
  std::string name() const override { return "threat"; }
  std::string description() const override {
    return "Z3 (eqs. 6-8): time in danger zones plus the depth integral; threats, uav.speed";
  }
  double value(const Scenario& s, const Waypoints& path) const override;
  double surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const override;
  bool has_gradient() const override { return true; }
  std::optional<double> feasible_bound(const Scenario& s) const override;

 private:
  SurrogateOptions options_;
};

// Z4, eqs. 9-11: yaw at interior waypoints and pitch of segments, relative to their limits.
class ManeuverTerm final : public CostTerm {
 public:
  explicit ManeuverTerm(SurrogateOptions options = {}) : options_(options) {}
  std::string name() const override { return "maneuver"; }
  std::string description() const override {
    return "Z4 (eqs. 9-11): yaw and pitch against uav.max_*_deg; maneuver.yaw_coeff, pitch_coeff";
  }
  double value(const Scenario& s, const Waypoints& path) const override;
  double surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const override;
  bool has_gradient() const override { return true; }
  std::optional<double> feasible_bound(const Scenario& s) const override;

 private:
  SurrogateOptions options_;
};

}  // namespace sprout
