// Z4, paper eqs. 9-11, with the cost-model's decisions: yaw only at interior waypoints, pitch
// over the Euclidean horizontal length.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sprout/standard_terms.hpp"

namespace sprout {
namespace {

constexpr double kShortLeg = 1e-9;  // a horizontal leg shorter than this has no heading
constexpr double kDegree = std::numbers::pi / 180.0;

// sqrt(a^2 + e^2) - e and its derivative with respect to a.
double soft_angle(double a, double e, double& da) {
  double r = std::sqrt(a * a + e * e);
  da = a / r;
  return r - e;
}

}  // namespace

double yaw_angle(const Waypoints& p, std::size_t j) {
  const Vec2 k1(p[j].x() - p[j - 1].x(), p[j].y() - p[j - 1].y());
  const Vec2 k2(p[j + 1].x() - p[j].x(), p[j + 1].y() - p[j].y());
  const double n1 = k1.norm(), n2 = k2.norm();
  if (n1 < kShortLeg || n2 < kShortLeg) return 0;
  return std::acos(std::clamp(k1.dot(k2) / (n1 * n2), -1.0, 1.0));
}

double pitch_angle(const Waypoints& p, std::size_t j) {
  const Vec3 d = p[j + 1] - p[j];
  return std::atan2(std::fabs(d.z()), std::hypot(d.x(), d.y()));
}

double ManeuverTerm::value(const Scenario& s, const Waypoints& path) const {
  const double yaw_scale = s.maneuver.yaw_coeff / (s.uav.max_yaw_deg * kDegree);
  const double pitch_scale = s.maneuver.pitch_coeff / (s.uav.max_pitch_deg * kDegree);
  double total = 0;
  for (std::size_t j = 1; j + 1 < path.size(); ++j) total += yaw_scale * yaw_angle(path, j);
  for (std::size_t j = 0; j + 1 < path.size(); ++j) total += pitch_scale * pitch_angle(path, j);
  return total;
}

// The yaw uses atan2(|c|, d) of the horizontal legs' cross product c and dot product d (the same
// angle as the arccos, without its infinite slope at 0), then rounds the kink of |angle| at 0.
double ManeuverTerm::surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const {
  const double yaw_scale = s.maneuver.yaw_coeff / (s.uav.max_yaw_deg * kDegree);
  const double pitch_scale = s.maneuver.pitch_coeff / (s.uav.max_pitch_deg * kDegree);
  const double e = options_.angle_smoothing;
  double total = 0;
  for (std::size_t j = 1; j + 1 < path.size(); ++j) {
    const Vec2 k1(path[j].x() - path[j - 1].x(), path[j].y() - path[j - 1].y());
    const Vec2 k2(path[j + 1].x() - path[j].x(), path[j + 1].y() - path[j].y());
    if (k1.norm() < kShortLeg || k2.norm() < kShortLeg) continue;
    const double c = k1.x() * k2.y() - k1.y() * k2.x();
    const double d = k1.dot(k2);
    const double phi = std::atan2(std::fabs(c), d);
    double dphi_soft = 0;
    total += yaw_scale * soft_angle(phi, e, dphi_soft);
    if (!grad) continue;
    const double sign = c > 0 ? 1.0 : (c < 0 ? -1.0 : 0.0);
    const double r2 = c * c + d * d;
    const double dphi_dc = d * sign / r2, dphi_dd = -std::fabs(c) / r2;
    const double w = yaw_scale * dphi_soft;
    // c = k1.x k2.y - k1.y k2.x, d = k1 . k2
    const Vec2 g_k1 = w * (dphi_dc * Vec2(k2.y(), -k2.x()) + dphi_dd * k2);
    const Vec2 g_k2 = w * (dphi_dc * Vec2(-k1.y(), k1.x()) + dphi_dd * k1);
    // k1 = P_j - P_{j-1}, k2 = P_{j+1} - P_j
    (*grad)[j - 1].head<2>() -= g_k1;
    (*grad)[j].head<2>() += g_k1 - g_k2;
    (*grad)[j + 1].head<2>() += g_k2;
  }
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const Vec3 d = path[j + 1] - path[j];
    const double h = std::hypot(d.x(), d.y());
    const double theta = std::atan2(std::fabs(d.z()), h);
    double dtheta_soft = 0;
    total += pitch_scale * soft_angle(theta, e, dtheta_soft);
    if (!grad) continue;
    const double r2 = d.z() * d.z() + h * h;
    if (r2 == 0) continue;
    const double sign = d.z() > 0 ? 1.0 : (d.z() < 0 ? -1.0 : 0.0);
    const double w = pitch_scale * dtheta_soft;
    Vec3 g(0, 0, w * h * sign / r2);
    if (h > 0) g.head<2>() = (-w * std::fabs(d.z()) / (r2 * h)) * d.head<2>();
    (*grad)[j] -= g;
    (*grad)[j + 1] += g;
  }
  return total;
}

}  // namespace sprout
