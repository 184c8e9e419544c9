#pragma once
// The smooth stand-in of SPSO's cost F for gradient-based refinement (spso_cost.hpp), and its
// analytic gradient. It is F term by term, with two changes that make it finite and
// differentiable almost everywhere:
//   J2  inside a cylinder (d < R + s) the hinge R + s + D - d goes on linearly instead of jumping
//       to infinity; sprout's own constraints keep the refined path out of the cylinders.
//   J3  the ground is read bilinearly instead of at the nearest pixel, and the band is not a
//       wall; sprout's altitude band and terrain checks keep the path above the ground.
// J1, J4 and the weights are SPSO's. Each term's derivative, at the equations of spso_cost.hpp:
//   J1  d|b - a| / db = (b - a) / |b - a|.
//   J2  d = |q|, q = a + t (b - a) - c in plan view, t clamped to [0, 1]: by the envelope theorem
//       (t minimises d) dd/da = (1 - t) q / d and dd/db = t q / d, for clamped t too.
//   J3  d|h - m| = sign(h - m) (dz - dH/dx dx - dH/dy dy), H the bilinear ground.
//   J4  the turning angle atan2(|u x v|, u . v) and the climbing angles atan2(w_z, |w_xy|) of the
//       node's two segments u = p_k - p_k-1, v = p_k+1 - p_k, differentiated as atan2(y, x):
//       d = (x dy - y dx) / (x^2 + y^2), in degrees as SPSO counts them.
// Where a derivative does not exist (a zero-length segment, a threat's centre on the segment, a
// node exactly on the band's middle) it is taken as 0. tests/test_spso_gradient.cpp checks the
// whole gradient against central differences.
#include <algorithm>
#include <cmath>

#include "spso_cost.hpp"

namespace spso {

// The plan-view distance of spso_cost.hpp's plan_distance, with its derivatives by a and b
// (their z components are 0) added times `scale` into ga, gb.
inline double plan_distance(const sprout::Vec3& c, const sprout::Vec3& a, const sprout::Vec3& b,
                            double scale, sprout::Vec3& ga, sprout::Vec3& gb) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((c.x() - a.x()) * dx + (c.y() - a.y()) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double qx = a.x() + t * dx - c.x(), qy = a.y() + t * dy - c.y();
  const double d = std::hypot(qx, qy);
  if (d > 0) {
    const sprout::Vec3 unit(qx / d, qy / d, 0.0);
    ga += scale * (1 - t) * unit;
    gb += scale * t * unit;
  }
  return d;
}

// atan2(y, x) in degrees and its derivatives by y and x.
struct Angle {
  double degrees = 0, d_dy = 0, d_dx = 0;
};
inline Angle angle_of(double y, double x) {
  Angle a;
  a.degrees = degrees(std::atan2(y, x));
  const double r2 = x * x + y * y;
  if (r2 > 0) {
    a.d_dy = degrees(x / r2);
    a.d_dx = degrees(-y / r2);
  }
  return a;
}

// The climbing angle of segment w, atan2(w_z, |w_xy|), with its derivative by w.
inline double climb_angle(const sprout::Vec3& w, sprout::Vec3& d_dw) {
  const double run = std::hypot(w.x(), w.y());
  const Angle a = angle_of(w.z(), run);
  d_dw = sprout::Vec3(run > 0 ? a.d_dx * w.x() / run : 0.0, run > 0 ? a.d_dx * w.y() / run : 0.0,
                      a.d_dy);
  return a.degrees;
}

// The surrogate's value; when grad is not null (one entry per waypoint), its gradient is ADDED
// into it, as sprout's CostTerm::surrogate asks.
inline double spso_surrogate(const sprout::Scenario& s, const sprout::Waypoints& p,
                             sprout::Waypoints* grad) {
  const std::size_t n = p.size();
  sprout::Waypoints g(n, sprout::Vec3::Zero());
  double j[4] = {0, 0, 0, 0};

  for (std::size_t k = 0; k + 1 < n; ++k) {  // J1
    const sprout::Vec3 w = p[k + 1] - p[k];
    const double len = w.norm();
    j[0] += len;
    if (len > 0) {
      g[k + 1] += kWeights[0] * w / len;
      g[k] -= kWeights[0] * w / len;
    }
  }

  const double size = s.uav.safe_radius, danger = kDangerPerSize * size;
  for (const auto& threat : s.threats) {  // J2: the hinge R + s + D - d, continued inside
    const double reach = threat.radius + size + danger;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      sprout::Vec3 ga = sprout::Vec3::Zero(), gb = sprout::Vec3::Zero();
      const double d = plan_distance(threat.center, p[k], p[k + 1], 1.0, ga, gb);
      if (d > reach) continue;
      j[1] += reach - d;
      g[k] -= kWeights[1] * ga;
      g[k + 1] -= kWeights[1] * gb;
    }
  }

  const double middle = 0.5 * (s.altitude.min + s.altitude.max);  // J3, nodes only
  for (std::size_t k = 1; k + 1 < n; ++k) {
    double dh_dx = 0, dh_dy = 0;
    const double ground = s.terrain ? s.terrain->height(p[k].x(), p[k].y(), dh_dx, dh_dy) : 0.0;
    const double off = p[k].z() - ground - middle;
    j[2] += std::fabs(off);
    const double sign = off > 0 ? 1.0 : off < 0 ? -1.0 : 0.0;
    g[k] += kWeights[2] * sign * sprout::Vec3(-dh_dx, -dh_dy, 1.0);
  }

  for (std::size_t k = 1; k + 1 < n; ++k) {  // J4
    const sprout::Vec3 u = p[k] - p[k - 1], v = p[k + 1] - p[k];
    const double cross = u.x() * v.y() - u.y() * v.x(), dot = u.x() * v.x() + u.y() * v.y();
    const Angle turning = angle_of(std::fabs(cross), dot);
    if (turning.degrees > kTurningLimitDeg) {
      j[3] += turning.degrees;
      const double sc = cross > 0 ? 1.0 : cross < 0 ? -1.0 : 0.0;
      // d|cross|/du = sc (v_y, -v_x), d|cross|/dv = sc (-u_y, u_x); d dot/du = v_xy, /dv = u_xy.
      const sprout::Vec3 du(turning.d_dy * sc * v.y() + turning.d_dx * v.x(),
                            -turning.d_dy * sc * v.x() + turning.d_dx * v.y(), 0.0);
      const sprout::Vec3 dv(-turning.d_dy * sc * u.y() + turning.d_dx * u.x(),
                            turning.d_dy * sc * u.x() + turning.d_dx * u.y(), 0.0);
      g[k - 1] -= kWeights[3] * du;
      g[k] += kWeights[3] * (du - dv);
      g[k + 1] += kWeights[3] * dv;
    }
    sprout::Vec3 dclimb_u, dclimb_v;
    const double change = climb_angle(v, dclimb_v) - climb_angle(u, dclimb_u);
    if (std::fabs(change) > kClimbLimitDeg) {
      j[3] += std::fabs(change);
      const double sc = change > 0 ? 1.0 : -1.0;
      g[k - 1] += kWeights[3] * sc * dclimb_u;
      g[k] -= kWeights[3] * sc * (dclimb_u + dclimb_v);
      g[k + 1] += kWeights[3] * sc * dclimb_v;
    }
  }

  if (grad) {
    for (std::size_t k = 0; k < n; ++k) (*grad)[k] += g[k];
  }
  double f = 0;
  for (int i = 0; i < 4; ++i) f += kWeights[i] * j[i];
  return f;
}

}  // namespace spso
