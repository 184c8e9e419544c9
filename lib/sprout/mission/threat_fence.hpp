#pragma once
// The threats as a ground station's exclusion fence. A geofence circle is 2-D (a vertical
// cylinder without floor or ceiling), so each threat becomes the circle of its hard radius around
// its axis: the radius the planner never lets a check node enter (cost-model §2). The danger
// radius only costs, and a path may legally fly through it, so it is not a fence.
#include <vector>

#include "sprout/scenario/geo_reference.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

struct FenceCircle {
  GeoPoint center;      // lat, lon of the threat's axis (alt_amsl: of the point converted)
  double radius_m = 0;  // the threat's hard radius
  std::size_t threat = 0;
};

// The local point whose latitude and longitude are a threat's fence centre: a sphere's centre; a
// cylinder's axis at the middle of its height inside the scenario's box (the tangent plane's
// verticals lean by millimetres per kilometre, so the height matters that little).
Vec3 fence_anchor(const Scenario& scenario, const ThreatZone& zone);

// One circle per threat, in the scenario's order, converted with `frame` (the mission's).
std::vector<FenceCircle> exclusion_circles(const Scenario& scenario, const GeoFrame& frame);

// How many (leg, threat) pairs have the leg's track on the map come within the threat's circle:
// legs that fly over or under a threat, feasibly, yet through its 2-D fence.
std::size_t fence_crossings(const Scenario& scenario, const Waypoints& points);

}  // namespace sprout
