#pragma once
// A Mission as the text of a file. Every number written is finite; latitudes and longitudes carry
// 8 decimals (about 1 mm), altitudes 3.
#include <string>

#include "sprout/mission/mission.hpp"

namespace sprout {

// QGroundControl plan file (fileType "Plan", version 1, mission version 2): the planned home
// position, a MAV_CMD_NAV_TAKEOFF (22) to the start, then MAV_CMD_NAV_WAYPOINT (16) items. Yaw
// (param 4) is null, QGroundControl's way of writing "keep the autopilot's heading behaviour".
// geoFence (version 2): every threat an exclusion circle (version 1) of its hard radius; no
// polygons, since scenarios have no polygon threats.
std::string qgc_plan_text(const Mission& mission);

// "QGC WPL 110": 12 tab-separated fields per line; item 0 is home (frame 0, AMSL), item 1 the
// take-off, then the waypoints. Unused parameters are 0.
std::string qgc_wpl_text(const Mission& mission);

// A GeoJSON FeatureCollection holding one LineString of [lon, lat, alt AMSL] (RFC 7946 order).
std::string geojson_text(const Mission& mission, const std::string& name);

}  // namespace sprout
