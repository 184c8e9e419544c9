#include "sprout/mission/threat_fence.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

double map_distance_to_leg(const Vec3& centre, const Vec3& a, const Vec3& b) {
  const double dx = b.x() - a.x(), dy = b.y() - a.y();
  const double length2 = dx * dx + dy * dy;
  const double t =
      length2 > 0
          ? std::clamp(((centre.x() - a.x()) * dx + (centre.y() - a.y()) * dy) / length2, 0.0, 1.0)
          : 0.0;
  return std::hypot(a.x() + t * dx - centre.x(), a.y() + t * dy - centre.y());
}

}  // namespace

Vec3 fence_anchor(const Scenario& scenario, const ThreatZone& zone) {
  if (zone.shape == ThreatShape::sphere) return zone.center;
  const double low = std::max(zone.z_min, scenario.bounds.min.z());
  const double high = std::min(zone.z_max, scenario.bounds.max.z());
  const double z =
      low <= high ? 0.5 * (low + high) : 0.5 * (scenario.bounds.min.z() + scenario.bounds.max.z());
  return {zone.center.x(), zone.center.y(), z};
}

std::vector<FenceCircle> exclusion_circles(const Scenario& scenario, const GeoFrame& frame) {
  std::vector<FenceCircle> circles;
  for (std::size_t o = 0; o < scenario.zones.size(); ++o) {
    const ThreatZone& zone = scenario.zones[o];
    const GeoPoint g = frame.to_geodetic(fence_anchor(scenario, zone));
    if (!std::isfinite(g.lat_deg) || !std::isfinite(g.lon_deg) || std::fabs(g.lat_deg) > 90 ||
        std::fabs(g.lon_deg) > 180) {
      throw InputError("threats[" + std::to_string(o) + "]",
                       "the centre does not convert to a valid latitude and longitude");
    }
    circles.push_back({g, zone.radii.hard, o});
  }
  return circles;
}

std::size_t fence_crossings(const Scenario& scenario, const Waypoints& points) {
  std::size_t crossings = 0;
  for (std::size_t j = 0; j + 1 < points.size(); ++j) {
    for (const auto& zone : scenario.zones) {
      if (map_distance_to_leg(zone.center, points[j], points[j + 1]) < zone.radii.hard) {
        ++crossings;
      }
    }
  }
  return crossings;
}

}  // namespace sprout
