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

MissionSummary summarise_mission(const Scenario& scenario, const Waypoints& path,
                                 const ThinnedPath& thinned, double tolerance,
                                 const std::string& altitude_frame, const Mission& mission,
                                 std::optional<double> min_clearance) {
  MissionSummary m;
  m.waypoints = path.size();
  m.mission_waypoints = thinned.points.size();
  m.thin_tolerance_m = tolerance;
  m.restored_for_safety = thinned.restored;
  m.altitude_frame = altitude_frame;
  m.safety = thinned.safety;
  m.home = mission.home;
  m.lowest_leg = lowest_leg(thinned.legs);
  m.min_leg_clearance = thinned.legs[m.lowest_leg].metres;
  m.min_clearance = min_clearance;
  m.restored_for_clearance = thinned.restored_for_clearance;
  m.fence_circles = mission.exclusion_circles.size();
  m.fence_crossings = fence_crossings(scenario, thinned.points);
  return m;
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
          {"min_leg_clearance", m.min_leg_clearance},
          {"lowest_leg", m.lowest_leg},
          {"min_clearance", m.min_clearance ? nlohmann::json(*m.min_clearance) : nullptr},
          {"restored_for_clearance", m.restored_for_clearance},
          {"fence_circles", m.fence_circles},
          {"fence_crossings", m.fence_crossings},
          {"home", {m.home.lat_deg, m.home.lon_deg, m.home.alt_amsl}}};
}

std::string mission_summary_line(const MissionSummary& m) {
  char clearance_restores[80] = "";
  char asked[80] = "";
  if (m.min_clearance) {
    std::snprintf(clearance_restores, sizeof clearance_restores, ", %zu for --min-clearance",
                  m.restored_for_clearance);
    std::snprintf(asked, sizeof asked, " (--min-clearance %.6g m)", *m.min_clearance);
  }
  char line[600];
  std::snprintf(line, sizeof line,
                "mission: %zu of %zu waypoints (within %.3g m, %zu put back for safety%s); the "
                "thinned legs, checked exactly: %s, threat clearance %s, terrain clearance %s; "
                "lowest leg %s above the ground%s\n",
                m.mission_waypoints, m.waypoints, m.thin_tolerance_m, m.restored_for_safety,
                clearance_restores, m.safety.feasible ? "feasible" : "NOT feasible",
                clearance_text(m.safety.min_threat_clearance).c_str(),
                clearance_text(m.safety.min_terrain_clearance).c_str(),
                clearance_text(m.min_leg_clearance).c_str(), asked);
  return line;
}

}  // namespace sprout
