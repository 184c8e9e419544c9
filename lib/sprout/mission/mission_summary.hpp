#pragma once
// What became of a path as a mission: how many waypoints thinning kept, and the exact check of
// the thinned legs. The result JSON's "mission" object and the line the command line prints are
// both made from it.
#include <nlohmann/json.hpp>

#include <optional>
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
  // The lowest the mission's legs fly above the ground, sampled every leg_clearance_step metres.
  double min_leg_clearance = 0;
  std::size_t lowest_leg = 0;           // its leg, 0 = start to the next waypoint
  std::optional<double> min_clearance;  // --min-clearance, when asked for
  std::size_t restored_for_clearance = 0;
  std::size_t fence_circles = 0;
  std::size_t fence_crossings = 0;  // (leg, threat) pairs whose track enters the circle
};

MissionSummary summarise_mission(const Scenario& scenario, const Waypoints& path,
                                 const ThinnedPath& thinned, double tolerance,
                                 const std::string& altitude_frame, const Mission& mission,
                                 std::optional<double> min_clearance = std::nullopt);

// {"waypoints", "mission_waypoints", "thin_tolerance_m", "restored_for_safety",
//  "altitude_frame", "feasible", "min_threat_clearance", "min_terrain_clearance" (m, null when
//  there is nothing to clear), "min_leg_clearance", "lowest_leg", "min_clearance" (null when not
//  asked for), "restored_for_clearance", "fence_circles", "fence_crossings",
//  "home": [lat, lon, alt AMSL]}.
nlohmann::json mission_summary_json(const MissionSummary& summary);

// "mission: 9 of 120 waypoints (within 2 m, 0 put back for safety); ...; lowest leg 10.281 m
// above the ground\n".
std::string mission_summary_line(const MissionSummary& summary);

}  // namespace sprout
