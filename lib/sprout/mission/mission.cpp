#include "sprout/mission/mission.hpp"

#include <cmath>

#include "sprout/base/input_error.hpp"
#include "sprout/mission/geo_frame.hpp"

namespace sprout {
namespace {

GeoPoint finite_geodetic(const GeoFrame& frame, const Vec3& p, std::size_t index) {
  const GeoPoint g = frame.to_geodetic(p);
  if (!std::isfinite(g.lat_deg) || !std::isfinite(g.lon_deg) || !std::isfinite(g.alt_amsl) ||
      std::fabs(g.lat_deg) > 90 || std::fabs(g.lon_deg) > 180) {
    throw InputError("path", "waypoint " + std::to_string(index) +
                                 " does not convert to a valid latitude, longitude and altitude");
  }
  return g;
}

}  // namespace

Mission make_mission(const Scenario& scenario, const Waypoints& points, AltitudeFrame frame) {
  if (points.size() < 2) throw InputError("path", "a mission needs at least 2 waypoints");
  const auto geo = make_geo_frame(scenario.geo);
  Mission m;
  m.frame = frame;
  m.cruise_speed = scenario.uav.speed;
  const Vec3& s = points.front();
  m.home = finite_geodetic(*geo, Vec3(s.x(), s.y(), scenario.ground(s.x(), s.y())), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    m.waypoints.push_back(finite_geodetic(*geo, points[i], i));
  }
  m.exclusion_circles = exclusion_circles(scenario, *geo);
  return m;
}

}  // namespace sprout
