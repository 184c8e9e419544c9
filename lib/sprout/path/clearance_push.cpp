#include "sprout/path/clearance_push.hpp"

namespace sprout {

Waypoints push_clear(const Scenario& scenario, Waypoints points, double margin) {
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    Vec3& p = points[i];
    for (const ThreatZone& zone : scenario.zones) {
      double l = 0;
      const double wanted = zone.radii.hard + margin;
      if (!zone.distance(p, l) || l >= wanted || l <= 0) continue;
      Vec3 out = p - zone.center;
      if (zone.shape == ThreatShape::cylinder) out.z() = 0;
      p += out * (wanted / l - 1);
    }
    if (scenario.terrain) {
      const double floor = scenario.ground(p.x(), p.y()) + scenario.uav.safe_radius + margin;
      if (p.z() < floor) p.z() = floor;
    }
  }
  return points;
}

}  // namespace sprout
