#pragma once
// Yaw and pitch (paper eq. 9, cost-model §4): at a waypoint of a path, as the exact Z4 and the
// feasibility check read them, and between two legs with their gradients, as the surrogate and
// the refiners' constraints use them. One formula for both: eq. 9's arccos computed as atan2,
// the same angle, but exact where the arccos form loses it to rounding (a straight line's
// cosine rounds to 1 - 1 ulp, whose arccos is 1.5e-8 rad rather than 0) and without its
// infinite slope at 0.
#include <cmath>
#include <cstddef>

#include "sprout/base/types.hpp"

namespace sprout {

// The yaw between horizontal legs k1 (into the waypoint) and k2 (out of it), as
// atan2(|k1 x k2|, k1 . k2). Writes the gradients with respect to k1 and k2 when asked. A leg
// shorter than 1e-9 m has no heading: the yaw is 0 with no gradient, and the function returns
// false.
inline bool yaw_between(const Vec2& k1, const Vec2& k2, double& phi, Vec2* d_k1, Vec2* d_k2) {
  phi = 0;
  if (k1.norm() < 1e-9 || k2.norm() < 1e-9) return false;
  const double c = k1.x() * k2.y() - k1.y() * k2.x(), d = k1.dot(k2);
  phi = std::atan2(std::fabs(c), d);
  if (d_k1 && d_k2) {
    const double sign = c > 0 ? 1.0 : (c < 0 ? -1.0 : 0.0);
    const double r2 = c * c + d * d;
    const double dphi_dc = d * sign / r2, dphi_dd = -std::fabs(c) / r2;
    *d_k1 = dphi_dc * Vec2(k2.y(), -k2.x()) + dphi_dd * k2;  // dc/dk1 = (k2.y, -k2.x), dd/dk1 = k2
    *d_k2 = dphi_dc * Vec2(-k1.y(), k1.x()) + dphi_dd * k1;
  }
  return true;
}

// The pitch of a leg d, atan2(|dz|, horizontal length) (eq. 9 with the Euclidean horizontal
// length), and its gradient with respect to d when asked (zero for a zero-length leg).
inline double leg_pitch(const Vec3& d, Vec3* d_d) {
  const double h = std::hypot(d.x(), d.y());
  const double theta = std::atan2(std::fabs(d.z()), h);
  if (d_d) {
    *d_d = Vec3::Zero();
    const double r2 = d.z() * d.z() + h * h;
    if (r2 > 0) {
      const double sign = d.z() > 0 ? 1.0 : (d.z() < 0 ? -1.0 : 0.0);
      d_d->z() = h * sign / r2;
      if (h > 0) d_d->head<2>() = (-std::fabs(d.z()) / (r2 * h)) * d.head<2>();
    }
  }
  return theta;
}

// The yaw at interior waypoint j of a path, between its horizontal legs in and out (0 when one
// is shorter than 1e-9 m).
inline double yaw_angle(const Waypoints& p, std::size_t j) {
  const Vec2 k1(p[j].x() - p[j - 1].x(), p[j].y() - p[j - 1].y());
  const Vec2 k2(p[j + 1].x() - p[j].x(), p[j + 1].y() - p[j].y());
  double phi = 0;
  yaw_between(k1, k2, phi, nullptr, nullptr);
  return phi;
}

// The pitch of segment j (from P_j to P_j+1), with the Euclidean horizontal length.
inline double pitch_angle(const Waypoints& p, std::size_t j) {
  const Vec3 d = p[j + 1] - p[j];
  return std::atan2(std::fabs(d.z()), std::hypot(d.x(), d.y()));
}

}  // namespace sprout
