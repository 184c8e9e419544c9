// Z4, paper eqs. 9-11, with the cost-model's decisions: yaw only at interior waypoints, pitch
// over the Euclidean horizontal length.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sprout/base/constants.hpp"
#include "sprout/base/smooth.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "sprout/path/path_angles.hpp"

namespace sprout {

double ManeuverTerm::value(const Scenario& s, const Waypoints& path) const {
  const double yaw_scale = s.maneuver.yaw_coeff / (s.uav.max_yaw_deg * kRadiansPerDegree);
  const double pitch_scale = s.maneuver.pitch_coeff / (s.uav.max_pitch_deg * kRadiansPerDegree);
  double total = 0;
  for (std::size_t j = 1; j + 1 < path.size(); ++j) total += yaw_scale * yaw_angle(path, j);
  for (std::size_t j = 0; j + 1 < path.size(); ++j) total += pitch_scale * pitch_angle(path, j);
  return total;
}

// The yaw of path_angles.hpp (the arccos's angle without its infinite slope at 0), then the kink
// of |angle| at 0 rounded by smooth::abs.
double ManeuverTerm::surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const {
  const double yaw_scale = s.maneuver.yaw_coeff / (s.uav.max_yaw_deg * kRadiansPerDegree);
  const double pitch_scale = s.maneuver.pitch_coeff / (s.uav.max_pitch_deg * kRadiansPerDegree);
  const double e = options_.angle_smoothing;
  double total = 0;
  for (std::size_t j = 1; j + 1 < path.size(); ++j) {
    const Vec2 k1(path[j].x() - path[j - 1].x(), path[j].y() - path[j - 1].y());
    const Vec2 k2(path[j + 1].x() - path[j].x(), path[j + 1].y() - path[j].y());
    double phi = 0;
    Vec2 g1, g2;
    if (!yaw_between(k1, k2, phi, grad ? &g1 : nullptr, grad ? &g2 : nullptr)) continue;
    double dphi_soft = 0;
    total += yaw_scale * smooth::abs(phi, e, dphi_soft);
    if (!grad) continue;
    const double w = yaw_scale * dphi_soft;
    // k1 = P_j - P_{j-1}, k2 = P_{j+1} - P_j
    (*grad)[j - 1].head<2>() -= w * g1;
    (*grad)[j].head<2>() += w * (g1 - g2);
    (*grad)[j + 1].head<2>() += w * g2;
  }
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    Vec3 g;
    const double theta = leg_pitch(path[j + 1] - path[j], grad ? &g : nullptr);
    double dtheta_soft = 0;
    total += pitch_scale * smooth::abs(theta, e, dtheta_soft);
    if (!grad) continue;
    g *= pitch_scale * dtheta_soft;
    (*grad)[j] -= g;
    (*grad)[j + 1] += g;
  }
  return total;
}

}  // namespace sprout
