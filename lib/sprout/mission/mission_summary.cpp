#include "sprout/mission/mission_summary.hpp"

#include <cmath>
#include <cstdio>

namespace sprout {
namespace {

nlohmann::json clearance_or_null(double metres) {
  return std::isfinite(metres) ? nlohmann::json(metres) : nlohmann::json(nullptr);
}

std::string clearance_text(double metres) {
  return std::isfinite(metres) ? std::to_string(metres).substr(0, 6) + " m" : "n/a";
}

}  // namespace

MissionSummary summarise_mission(const Waypoints& path, const ThinnedPath& thinned,
                                 double tolerance, const std::string& altitude_frame,
                                 const Mission& mission) {
  return {path.size(),    thinned.points.size(), tolerance,   thinned.restored,
          altitude_frame, thinned.safety,        mission.home};
}

nlohmann::json mission_summary_json(const MissionSummary& m) {
  return {{"waypoints", m.waypoints},
          {"mission_waypoints", m.mission_waypoints},
          {"thin_tolerance_m", m.thin_tolerance_m},
          {"restored_for_safety", m.restored_for_safety},
          {"altitude_frame", m.altitude_frame},
          {"feasible", m.safety.feasible},
          {"min_threat_clearance", clearance_or_null(m.safety.min_threat_clearance)},
          {"min_terrain_clearance", clearance_or_null(m.safety.min_terrain_clearance)},
          {"home", {m.home.lat_deg, m.home.lon_deg, m.home.alt_amsl}}};
}

std::string mission_summary_line(const MissionSummary& m) {
  char line[400];
  std::snprintf(line, sizeof line,
                "mission: %zu of %zu waypoints (within %.3g m, %zu put back for safety); the "
                "thinned legs, checked exactly: %s, threat clearance %s, terrain clearance %s\n",
                m.mission_waypoints, m.waypoints, m.thin_tolerance_m, m.restored_for_safety,
                m.safety.feasible ? "feasible" : "NOT feasible",
                clearance_text(m.safety.min_threat_clearance).c_str(),
                clearance_text(m.safety.min_terrain_clearance).c_str());
  return line;
}

}  // namespace sprout
