#pragma once
// A foreign cost model as a sprout cost term: the cost F of SPSO (Phung & Ha, "Safety-enhanced UAV
// path planning with spherical vector-based particle swarm optimization", Applied Soft Computing
// 2021), written from its published formulas, so that sprout's planners can be measured on SPSO's
// own benchmark (examples/scenarios/spso.json, docs/comparison.md). docs/embedding.md walks
// through it.
//
//   F = 5 J1 + J2 + 10 J3 + J4 over the path's waypoints: the start, n = 10 nodes, the goal.
//   J1  the polyline's length.
//   J2  per threat (a vertical cylinder, centre c and radius R) and segment, with d the plan-view
//       distance from c to the segment: 0 when d > R + s + D, infinite when d < R + s, else
//       R + s + D - d; s the drone's size (uav.safe_radius), D = 10 s its danger distance.
//   J3  per node, with h its height above the ground at the nearest pixel: |h - (h_min + h_max)/2|,
//       the band's middle (altitude.min, altitude.max); infinite when h < 0.
//   J4  per node, the turning angle between its two segments in plan view, when over 45 degrees,
//       plus the change of climbing angle (atan of rise over plan-view run), when over 45 degrees.
//
// The cost term built on it, SpsoCost (spso_term.hpp), scores paths of exactly 12 waypoints, as
// SPSO does; its smooth surrogate for refinement, with an analytic gradient, is spso_surrogate.hpp.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "sprout/scenario/scenario.hpp"

namespace spso {

inline constexpr std::size_t kNodes = 10;
inline constexpr double kTurningLimitDeg = 45, kClimbLimitDeg = 45;
inline constexpr double kWeights[4] = {5, 1, 10, 1};  // b1..b4 of F
inline constexpr double kDangerPerSize = 10;          // D = 10 s

// Plan-view distance from c to the segment a-b (the closest point clamped to the segment).
inline double plan_distance(const sprout::Vec3& c, const sprout::Vec3& a, const sprout::Vec3& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((c.x() - a.x()) * dx + (c.y() - a.y()) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.x() + t * dx - c.x(), a.y() + t * dy - c.y());
}

inline double degrees(double radians) {
  return radians * 180.0 / M_PI;
}

// The ground at the pixel nearest (x, y), as SPSO reads its map: H(round(y), round(x)).
inline double nearest_pixel_ground(const sprout::Scenario& s, double x, double y) {
  if (!s.terrain) return 0.0;
  const auto& t = *s.terrain;
  const double cx = t.origin_x() + t.cell_size() * std::round((x - t.origin_x()) / t.cell_size());
  const double cy = t.origin_y() + t.cell_size() * std::round((y - t.origin_y()) / t.cell_size());
  return t.height(cx, cy);
}

struct Parts {
  double j[4] = {0, 0, 0, 0};
  std::string infinite;  // why F is infinite; empty when it is finite
  double total() const {
    if (!infinite.empty()) return std::numeric_limits<double>::infinity();
    double f = 0;
    for (int i = 0; i < 4; ++i) f += kWeights[i] * j[i];
    return f;
  }
};

// F and its parts, exactly as SPSO computes them.
inline Parts spso_parts(const sprout::Scenario& s, const sprout::Waypoints& p) {
  Parts out;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k + 1 < n; ++k) out.j[0] += (p[k + 1] - p[k]).norm();  // J1

  const double size = s.uav.safe_radius, danger = kDangerPerSize * size;
  for (std::size_t o = 0; o < s.threats.size(); ++o) {  // J2
    const auto& threat = s.threats[o];
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double d = plan_distance(threat.center, p[k], p[k + 1]);
      if (d > threat.radius + size + danger) continue;
      if (d < threat.radius + size && out.infinite.empty()) {
        out.infinite = "segment " + std::to_string(k) + " collides with threat " +
                       std::to_string(o) + " (SPSO's J2)";
      }
      out.j[1] += threat.radius + size + danger - d;
    }
  }

  const double middle = 0.5 * (s.altitude.min + s.altitude.max);  // J3, nodes only
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double h = p[k].z() - nearest_pixel_ground(s, p[k].x(), p[k].y());
    if (h < 0 && out.infinite.empty()) {
      out.infinite = "node " + std::to_string(k) + " is below the ground (SPSO's J3)";
    }
    out.j[2] += std::fabs(h - middle);
  }

  for (std::size_t k = 1; k + 1 < n; ++k) {  // J4
    const sprout::Vec3 a = p[k] - p[k - 1], b = p[k + 1] - p[k];
    const double run_a = std::hypot(a.x(), a.y()), run_b = std::hypot(b.x(), b.y());
    const double cross = a.x() * b.y() - a.y() * b.x(), dot = a.x() * b.x() + a.y() * b.y();
    const double turning = degrees(std::atan2(std::fabs(cross), dot));
    if (turning > kTurningLimitDeg) out.j[3] += turning;
    const double climb_change =
        std::fabs(degrees(std::atan2(b.z(), run_b)) - degrees(std::atan2(a.z(), run_a)));
    if (climb_change > kClimbLimitDeg) out.j[3] += climb_change;
  }
  return out;
}

}  // namespace spso
