#pragma once
// A path as a mission a ground station flies: home on the ground under the start, a take-off
// climb to the start, then one waypoint per (thinned) path point to the target, and the threats
// as exclusion circles. Formats:
// QGroundControl .plan (JSON), QGC WPL 110 text and GeoJSON (mission_formats.hpp).
#include <string>
#include <vector>

#include "sprout/mission/threat_fence.hpp"
#include "sprout/scenario/geo_reference.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

// MAVLink frames for the waypoints' altitudes: MAV_FRAME_GLOBAL (0, metres AMSL) or
// MAV_FRAME_GLOBAL_RELATIVE_ALT (3, metres above home).
enum class AltitudeFrame { amsl = 0, relative = 3 };

struct Mission {
  GeoPoint home;                    // the ground under the start (terrain height, or z = 0)
  std::vector<GeoPoint> waypoints;  // start (the take-off's goal) ... target, altitudes AMSL
  AltitudeFrame frame = AltitudeFrame::relative;
  double cruise_speed = 20;                    // m/s, the scenario's uav.speed
  std::vector<FenceCircle> exclusion_circles;  // one per threat (threat_fence.hpp)
  // The altitude a mission item carries in `frame`.
  double item_altitude(const GeoPoint& p) const {
    return frame == AltitudeFrame::amsl ? p.alt_amsl : p.alt_amsl - home.alt_amsl;
  }
};

// Throws InputError("geo", ...) when the scenario has no georeference, and
// InputError("path", ...) for fewer than 2 points or a point that does not convert to a finite
// latitude, longitude and altitude.
Mission make_mission(const Scenario& scenario, const Waypoints& points, AltitudeFrame frame);

}  // namespace sprout
