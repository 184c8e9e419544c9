#include "sprout/mission/mission_formats.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace sprout {
namespace {

using nlohmann::json;

constexpr int kNavWaypoint = 16;      // MAV_CMD_NAV_WAYPOINT
constexpr int kNavTakeoff = 22;       // MAV_CMD_NAV_TAKEOFF
constexpr int kFrameAmsl = 0;         // MAV_FRAME_GLOBAL
constexpr int kAutopilotGeneric = 0;  // MAV_AUTOPILOT_GENERIC: the plan suits any autopilot
constexpr int kFixedWing = 1;         // MAV_TYPE_FIXED_WING: the paper's UAV flies at 20 m/s

double rounded(double x, double scale) {
  return std::round(x * scale) / scale;
}
double degrees(double x) {
  return rounded(x, 1e8);
}
double metres(double x) {
  return rounded(x, 1e3);
}

json plan_item(int jump_id, int command, int frame, const GeoPoint& p, double altitude) {
  return {{"autoContinue", true},
          {"command", command},
          {"doJumpId", jump_id},
          {"frame", frame},
          {"params", {0, 0, 0, nullptr, degrees(p.lat_deg), degrees(p.lon_deg), metres(altitude)}},
          {"type", "SimpleItem"}};
}

std::string wpl_line(int index, bool current, int frame, int command, const GeoPoint& p,
                     double altitude) {
  char line[256];
  std::snprintf(line, sizeof line, "%d\t%d\t%d\t%d\t0\t0\t0\t0\t%.8f\t%.8f\t%.3f\t1\n", index,
                current ? 1 : 0, frame, command, p.lat_deg, p.lon_deg, altitude);
  return line;
}

// QGroundControl's geofence circle (version 1): exclusion, since a threat is a place not to go.
json fence_circle(const FenceCircle& c) {
  return {{"circle",
           {{"center", {degrees(c.center.lat_deg), degrees(c.center.lon_deg)}},
            {"radius", metres(c.radius_m)}}},
          {"inclusion", false},
          {"version", 1}};
}

}  // namespace

std::string qgc_plan_text(const Mission& m) {
  const int frame = static_cast<int>(m.frame);
  json items = json::array();
  int jump_id = 1;
  items.push_back(plan_item(jump_id++, kNavTakeoff, frame, m.waypoints.front(),
                            m.item_altitude(m.waypoints.front())));
  for (std::size_t i = 1; i < m.waypoints.size(); ++i) {
    items.push_back(
        plan_item(jump_id++, kNavWaypoint, frame, m.waypoints[i], m.item_altitude(m.waypoints[i])));
  }
  json circles = json::array();
  for (const auto& c : m.exclusion_circles) circles.push_back(fence_circle(c));
  json plan = {{"fileType", "Plan"},
               {"version", 1},
               {"groundStation", "sprout"},
               {"geoFence", {{"circles", circles}, {"polygons", json::array()}, {"version", 2}}},
               {"rallyPoints", {{"points", json::array()}, {"version", 2}}},
               {"mission",
                {{"version", 2},
                 {"firmwareType", kAutopilotGeneric},
                 {"vehicleType", kFixedWing},
                 {"cruiseSpeed", m.cruise_speed},
                 {"hoverSpeed", 5},
                 {"plannedHomePosition",
                  {degrees(m.home.lat_deg), degrees(m.home.lon_deg), metres(m.home.alt_amsl)}},
                 {"items", items}}}};
  return plan.dump(4) + "\n";
}

std::string qgc_wpl_text(const Mission& m) {
  const int frame = static_cast<int>(m.frame);
  std::string text = "QGC WPL 110\n";
  text += wpl_line(0, true, kFrameAmsl, kNavWaypoint, m.home, m.home.alt_amsl);
  text += wpl_line(1, false, frame, kNavTakeoff, m.waypoints.front(),
                   m.item_altitude(m.waypoints.front()));
  for (std::size_t i = 1; i < m.waypoints.size(); ++i) {
    text += wpl_line(static_cast<int>(i) + 1, false, frame, kNavWaypoint, m.waypoints[i],
                     m.item_altitude(m.waypoints[i]));
  }
  return text;
}

std::string geojson_text(const Mission& m, const std::string& name) {
  json coordinates = json::array();
  // Unrounded (17 significant digits): GeoJSON is data as well as a map layer, and `sprout eval
  // --path` reads it back as the same points (docs/missions.md). The .plan and WPL files, for
  // ground stations, keep 8 decimals of a degree and 3 of a metre.
  for (const auto& p : m.waypoints) coordinates.push_back({p.lon_deg, p.lat_deg, p.alt_amsl});
  json collection = {
      {"type", "FeatureCollection"},
      {"features",
       {{{"type", "Feature"},
         {"properties", {{"name", name}, {"altitude", "metres above mean sea level"}}},
         {"geometry", {{"type", "LineString"}, {"coordinates", coordinates}}}}}}};
  return collection.dump(2) + "\n";
}

}  // namespace sprout
