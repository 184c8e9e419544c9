#pragma once
// The vertical section under a path: points along it close enough together to resolve the
// terrain and the threats between waypoints, and the vertical extent of a threat zone at a
// horizontal distance from its axis. The profile draws the section; the top view uses it to say
// how a path clears the threats whose disks it crosses.
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/threat.hpp"

namespace sprout::svg {

// A point of the section: the horizontal distance flown to it, and where it is.
struct Station {
  double s;
  double x, y, z;
};

// Horizontal distance flown at each waypoint, from 0 at the first.
std::vector<double> distances(const Waypoints& path);

// Stations along the path no further apart than `step` (horizontally), the waypoints among them.
std::vector<Station> stations(const Waypoints& path, double step);

// The vertical extent [lo, hi] of a zone of radius r (its hard or danger radius) at horizontal
// distance d from its centre or axis, or false where the section misses it: a sphere's is a
// chord, a cylinder's its whole height (either end may be infinite).
bool zone_section(const ThreatZone& zone, double r, double d, double& lo, double& hi);

}  // namespace sprout::svg
