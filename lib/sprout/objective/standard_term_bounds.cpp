// Upper bounds of Z1..Z4 over every feasible path of a scenario (CostTerm::feasible_bound): what
// lets pagmo's seeders rank every infeasible path above every feasible one (docs/pagmo.md). A
// feasible path has N = evaluation.samples waypoints inside the box; D is the box's diagonal and
// H its height.
#include <numbers>

#include "sprout/base/constants.hpp"
#include "sprout/objective/standard_terms.hpp"

namespace sprout {
namespace {

double segments_of(const Scenario& s) {
  return static_cast<double>(s.evaluation.samples) - 1.0;
}

double longest_feasible_path(const Scenario& s) {
  return segments_of(s) * (s.bounds.max - s.bounds.min).norm();
}

}  // namespace

// Z1 (eq. 3) <= (N-1) D: no segment is longer than the diagonal.
std::optional<double> LengthTerm::feasible_bound(const Scenario& s) const {
  return longest_feasible_path(s);
}

// Z2 (eqs. 4-5) <= h_k (N-1) H: no segment climbs or descends more than the box is high.
std::optional<double> AltitudeTerm::feasible_bound(const Scenario& s) const {
  return s.altitude.cost_per_meter * segments_of(s) * (s.bounds.max.z() - s.bounds.min.z());
}

// Z3 (eqs. 6-8) <= Z1_max sum_o (1/v_u + L_o): per segment and threat, C_t <= s_j / v_u and
// C_d <= L_o s_j (the trapezoid weights sum to s_j).
std::optional<double> ThreatTerm::feasible_bound(const Scenario& s) const {
  double per_metre = 0;
  for (const auto& zone : s.zones) per_metre += 1.0 / s.uav.speed + zone.radii.danger;
  return longest_feasible_path(s) * per_metre;
}

// Z4 (eqs. 9-11) <= (N-2) K_t pi / phi_max + (N-1) K_c (pi/2) / theta_max: no yaw exceeds pi,
// no pitch pi/2.
std::optional<double> ManeuverTerm::feasible_bound(const Scenario& s) const {
  const double yaw =
      s.maneuver.yaw_coeff * std::numbers::pi / (s.uav.max_yaw_deg * kRadiansPerDegree);
  const double pitch =
      s.maneuver.pitch_coeff * (std::numbers::pi / 2) / (s.uav.max_pitch_deg * kRadiansPerDegree);
  return (segments_of(s) - 1.0) * yaw + segments_of(s) * pitch;
}

}  // namespace sprout
