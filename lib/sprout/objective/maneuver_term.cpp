// Z4, paper eqs. 9-11, with the cost-model's decisions: yaw only at interior waypoints, pitch
// over the Euclidean horizontal length.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sprout/base/constants.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "sprout/path/path_angles.hpp"

namespace sprout {
namespace {

// sqrt(a^2 + e^2) - e and its derivative with respect to a.
double soft_angle(double a, double e, double& da) {
  double r = std::sqrt(a * a + e * e);
  da = a / r;
  return r - e;
}

}  // namespace

// eq. 9's arccos(k_j . k_j+1 / |k_j||k_j+1|), computed as atan2(|k_j x k_j+1|, k_j . k_j+1): the
// same angle, but exact where the arccos form loses it to rounding (a straight line's cosine
// rounds to 1 - 1 ulp, whose arccos is 1.5e-8 rad rather than 0).
double yaw_angle(const Waypoints& p, std::size_t j) {
  const Vec2 k1(p[j].x() - p[j - 1].x(), p[j].y() - p[j - 1].y());
  const Vec2 k2(p[j + 1].x() - p[j].x(), p[j + 1].y() - p[j].y());
  double phi = 0;
  turn_angle(k1, k2, phi, nullptr, nullptr);
  return phi;
}

double pitch_angle(const Waypoints& p, std::size_t j) {
  const Vec3 d = p[j + 1] - p[j];
  return std::atan2(std::fabs(d.z()), std::hypot(d.x(), d.y()));
}

double ManeuverTerm::value(const Scenario& s, const Waypoints& path) const {
  const double yaw_scale = s.maneuver.yaw_coeff / (s.uav.max_yaw_deg * kRadiansPerDegree);
  const double pitch_scale = s.maneuver.pitch_coeff / (s.uav.max_pitch_deg * kRadiansPerDegree);
  double total = 0;
  for (std::size_t j = 1; j + 1 < path.size(); ++j) total += yaw_scale * yaw_angle(path, j);
  for (std::size_t j = 0; j + 1 < path.size(); ++j) total += pitch_scale * pitch_angle(path, j);
  return total;
}

// The yaw uses turn_angle (the arccos's angle without its infinite slope at 0), then rounds the
// kink of |angle| at 0.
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
    if (!turn_angle(k1, k2, phi, grad ? &g1 : nullptr, grad ? &g2 : nullptr)) continue;
    double dphi_soft = 0;
    total += yaw_scale * soft_angle(phi, e, dphi_soft);
    if (!grad) continue;
    const double w = yaw_scale * dphi_soft;
    // k1 = P_j - P_{j-1}, k2 = P_{j+1} - P_j
    (*grad)[j - 1].head<2>() -= w * g1;
    (*grad)[j].head<2>() += w * (g1 - g2);
    (*grad)[j + 1].head<2>() += w * g2;
  }
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    Vec3 g;
    const double theta = climb_angle(path[j + 1] - path[j], grad ? &g : nullptr);
    double dtheta_soft = 0;
    total += pitch_scale * soft_angle(theta, e, dtheta_soft);
    if (!grad) continue;
    g *= pitch_scale * dtheta_soft;
    (*grad)[j] -= g;
    (*grad)[j + 1] += g;
  }
  return total;
}

}  // namespace sprout
