#pragma once
// The check nodes of a segment (cost-model §3): m = max(1, ceil(s / step)) equal steps, nodes
// d_k = A + (k/m)(B - A), k = 0..m, with trapezoid weights (half at both ends); m is capped at
// kMaxSegmentSteps.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "sprout/base/types.hpp"
#include "sprout/scenario/threat.hpp"

namespace sprout {

// A path `sprout eval` accepts has at most kMaxPathCheckNodes check nodes in all (path_io.hpp):
// four times a straight line across the largest box a scenario may have (scenario_validate.cpp),
// and a tenth of a second of evaluation. No segment has more steps than that either: a seeder's or
// refiner's path that strays far out of the box is checked more coarsely there instead of for
// hours, and without an overflowing cast.
inline constexpr std::size_t kMaxPathCheckNodes = 4'000'000;
inline constexpr std::size_t kMaxSegmentSteps = kMaxPathCheckNodes;

// ceil(length / step), at least 1, as a double: it may be beyond any count (inf), and is 1 for a
// NaN length.
inline double segment_steps(double length, double step) {
  return std::max(1.0, std::ceil(length / step));
}

struct SegmentNodes {
  Vec3 a, delta;   // first node and B - A
  double length;   // s_j
  std::size_t m;   // number of steps; nodes are k = 0..m
  double spacing;  // h_j = s_j / m

  SegmentNodes(const Vec3& from, const Vec3& to, double step)
      : a(from), delta(to - from), length(delta.norm()) {
    const double steps = segment_steps(length, step);
    m = steps < static_cast<double>(kMaxSegmentSteps) ? static_cast<std::size_t>(steps)
                                                      : kMaxSegmentSteps;
    spacing = length / static_cast<double>(m);
  }
  double t(std::size_t k) const { return static_cast<double>(k) / static_cast<double>(m); }
  Vec3 node(std::size_t k) const { return a + t(k) * delta; }
  // Trapezoid weight w_k of cost-model §4 (Z3's C_d).
  double weight(std::size_t k) const { return (k == 0 || k == m) ? 0.5 * spacing : spacing; }
};

// A lower bound of the distance l (as the zone measures it) from any point of segment [a, b] to
// the zone: the exact minimum over the continuous segment, ignoring a cylinder's z limits. Used to
// skip (segment, threat) pairs that cannot reach a radius.
inline double segment_distance_lower_bound(const ThreatZone& zone, const Vec3& a, const Vec3& b) {
  Vec3 d = b - a;
  Vec3 w = zone.center - a;
  if (zone.shape == ThreatShape::cylinder) {
    d.z() = 0;
    w.z() = 0;
  }
  double dd = d.squaredNorm();
  double t = dd > 0 ? std::clamp(w.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (w - t * d).norm();
}

}  // namespace sprout
