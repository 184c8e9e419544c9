#pragma once
// The obstacle model of one planning run: which radius makes a threat solid (R_o for PGPP, the
// threat sphere's R_hard for MSPGPP, eq. 18) and the clearance tests that a seeder's steps share:
// the plant-growth light field and growth step, and RRT's tree, see the same obstacles.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

class ObstacleModel {
 public:
  // threat_sphere: a threat is solid out to radii.hard (eq. 18, cost-model §2) instead of R_o.
  ObstacleModel(const Scenario& scenario, bool threat_sphere);

  const Scenario& scenario() const { return *scenario_; }
  // The radius within which zone o is solid for this run (l <= radius collides, as in eq. 7).
  double radius(std::size_t o) const { return radius_[o]; }

  // Whether a node may stand at p: inside the box and the altitude band (eq. 4), outside every
  // threat, and at least R_u above the terrain (cost-model §5).
  bool free_point(const Vec3& p) const;
  // Whether p lies in a threat (l <= radius).
  bool in_threat(const Vec3& p) const;
  // Whether the growth a -> b is clear: b is a free point and every check node of the segment
  // (spacing evaluation.threat_step, cost-model §3) is outside every threat and above terrain +
  // R_u. a is assumed clear already (it is a grown node). The box and an absolute altitude band
  // are convex, so the end points decide them.
  bool segment_clear(const Vec3& a, const Vec3& b) const;
  // Whether every waypoint is a free_point and every segment segment_clear: built with
  // threat_sphere, exactly assess_safety's verdict (feasibility.hpp), which Objective::total needs
  // alone, ending at the first violation.
  bool path_clear(const Waypoints& path) const;
  // Whether the straight line a -> b passes within radius(o) of zone o (a shadow, eq. 14), exactly
  // over the continuous segment; a cylinder counts only the part of the line inside its z range.
  // Inline for a sphere and for a line inside a cylinder's band (an endless cylinder's every
  // line): the light field asks it of many cubes per bud.
  bool occludes(std::size_t o, const Vec3& a, const Vec3& b) const {
    const ThreatZone& zone = scenario_->zones[o];
    if (zone.shape == ThreatShape::sphere) {
      return segment_distance_lower_bound(zone, a, b) <= radius_[o];
    }
    // Inside the band already: the clip would keep t0 = 0 and t1 = 1 exactly, so the same ends,
    // a + 0 d = a and a + 1 d, without its divisions.
    if (std::min(a.z(), b.z()) >= zone.z_min && std::max(a.z(), b.z()) <= zone.z_max) {
      return segment_distance_lower_bound(zone, a, Vec3(a + (b - a))) <= radius_[o];
    }
    return occludes_clipped(o, a, b);
  }
  // Whether any threat occludes a -> b.
  bool occluded(const Vec3& a, const Vec3& b) const;

 private:
  // occludes() for a cylinder the line leaves or enters: the part inside [z_min, z_max].
  bool occludes_clipped(std::size_t o, const Vec3& a, const Vec3& b) const;

  const Scenario* scenario_;
  std::vector<double> radius_;
};

}  // namespace sprout
