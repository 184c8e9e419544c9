#pragma once
// Yaw and pitch with their gradients, in the smooth forms the surrogate and the constraints use.
// (The exact Z4 keeps the cost model's arccos: standard_terms.hpp yaw_angle / pitch_angle.)
#include <cmath>

#include "sprout/base/types.hpp"

namespace sprout {

// The turn between horizontal legs k1 (into the waypoint) and k2 (out of it), as
// atan2(|k1 x k2|, k1 . k2): the arccos of eq. 9 without its infinite slope at 0. Writes the
// gradients with respect to k1 and k2 when asked. A leg shorter than 1e-9 m has no heading: the
// turn is 0 with no gradient, and the function returns false.
inline bool turn_angle(const Vec2& k1, const Vec2& k2, double& phi, Vec2* d_k1, Vec2* d_k2) {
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
inline double climb_angle(const Vec3& d, Vec3* d_d) {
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

}  // namespace sprout
