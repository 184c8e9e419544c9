// The verdict of assess_safety alone (feasibility.hpp): the same tests on the same check nodes,
// without the clearances, the angles or the notes, ending at the first violation.
#include <algorithm>
#include <vector>

#include "sprout/objective/feasibility.hpp"
#include "sprout/objective/node_scan.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout {
namespace {

// Waypoints inside the bounds box and the altitude band (eq. 4).
bool waypoints_allowed(const Scenario& s, const Waypoints& path) {
  for (const Vec3& p : path) {
    if (!s.bounds.contains(p)) return false;
    const double alt = s.altitude_of(p);
    if (alt < s.altitude.min || alt > s.altitude.max) return false;
  }
  return true;
}

// No check node of the segment within a threat's hard radius (eq. 7's l_k <= R).
bool clear_of_threats(const Scenario& s, const Vec3& a, const Vec3& b, const SegmentNodes& seg) {
  thread_local std::vector<std::size_t> near;
  threats_near(s, a, b, 0.0, near, false);  // any one decides: order is free
  for (const std::size_t o : near) {
    const ThreatZone& zone = s.zones[o];
    const double hard = zone.radii.hard;
    // Most of a dense scene's answer lies beyond reach: the box test first, then the exact bound.
    if (surely_beyond(zone, a, b, hard) || segment_distance_lower_bound(zone, a, b) > hard) {
      continue;
    }
    for (std::size_t k = 0; k <= seg.m; ++k) {
      double l = 0;
      if (zone.distance(seg.node(k), l) && l <= hard) return false;
    }
  }
  return true;
}

// No check node of the segment below terrain + R_u ([decision], cost-model §5). A bilinear cell
// never rises above its corners: a segment above its blocks' maxima + R_u is clear.
bool clear_of_terrain(const Scenario& s, const Vec3& a, const Vec3& b, const SegmentNodes& seg) {
  if (!s.terrain) return true;
  const HeightField& ground = *s.terrain;
  const double top = ground.max_height_in(std::min(a.x(), b.x()), std::max(a.x(), b.x()),
                                          std::min(a.y(), b.y()), std::max(a.y(), b.y()));
  if (std::min(a.z(), b.z()) - top >= s.uav.safe_radius) return true;
  for (std::size_t k = 0; k <= seg.m; ++k) {
    const Vec3 d = seg.node(k);
    if (d.z() - ground.height(d.x(), d.y()) < s.uav.safe_radius) return false;
  }
  return true;
}

}  // namespace

bool path_feasible(const Scenario& s, const Waypoints& path) {
  if (!waypoints_allowed(s, path)) return false;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const SegmentNodes seg(path[j], path[j + 1], s.evaluation.threat_step);
    if (!clear_of_threats(s, path[j], path[j + 1], seg)) return false;
    if (!clear_of_terrain(s, path[j], path[j + 1], seg)) return false;
  }
  return true;
}

}  // namespace sprout
