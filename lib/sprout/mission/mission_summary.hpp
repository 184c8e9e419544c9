#pragma once
// What became of a path as a mission: how many waypoints thinning kept, and the exact check of
// the thinned legs. The result JSON's "mission" object and the line the command line prints are
// both made from it.
#include <nlohmann/json.hpp>

#include <string>

#include "sprout/mission/mission.hpp"
#include "sprout/mission/path_thinning.hpp"

namespace sprout {

struct MissionSummary {
  std::size_t waypoints = 0;          // of the path
  std::size_t mission_waypoints = 0;  // after thinning
  double thin_tolerance_m = 0;
  std::size_t restored_for_safety = 0;
  std::string altitude_frame;  // "relative" or "amsl"
  SafetyReport safety;         // of the thinned legs, exact
  GeoPoint home;
};

MissionSummary summarise_mission(const Waypoints& path, const ThinnedPath& thinned,
                                 double tolerance, const std::string& altitude_frame,
                                 const Mission& mission);

// {"waypoints", "mission_waypoints", "thin_tolerance_m", "restored_for_safety",
//  "altitude_frame", "feasible", "min_threat_clearance", "min_terrain_clearance" (m, null when
//  there is nothing to clear), "home": [lat, lon, alt AMSL]}.
nlohmann::json mission_summary_json(const MissionSummary& summary);

// "mission: 9 of 120 waypoints (within 2 m, 0 put back for safety); ...\n".
std::string mission_summary_line(const MissionSummary& summary);

}  // namespace sprout
