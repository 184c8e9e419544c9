#pragma once
// The infinite branches of Z (cost-model §5) and the safety figures of a path (cost-model §6).
#include <optional>
#include <string>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

enum class ViolationKind { outside_bounds, altitude_band, threat_collision, terrain_collision };
const char* to_string(ViolationKind kind);

// One kind of violation (per threat, for collisions): how many waypoints or check nodes break it,
// and the first of them.
struct Violation {
  ViolationKind kind;
  std::optional<std::size_t> threat;    // threat_collision only
  std::size_t count = 0;                // waypoints (bounds, altitude) or check nodes (collisions)
  std::size_t segment_or_waypoint = 0;  // of the first offender: waypoint index, or segment index
  Vec3 where = Vec3::Zero();            // the first offending point
  double worst = 0;                     // deepest violation, m
  std::string message;
};

struct SafetyReport {
  bool feasible = true;
  std::vector<Violation> violations;
  // min over check nodes of l_k - R_hard; +inf when no node is measured by any threat.
  double min_threat_clearance = 0;
  // min over check nodes of z - terrain(x, y) (height above ground); NaN without terrain.
  double min_terrain_clearance = 0;
  double max_yaw_deg = 0, max_pitch_deg = 0;
  bool within_maneuver_limits = true;
};

// Exact, node by node, as cost-model §3 and §5 define it. Requires a path of n >= 2 waypoints.
// with_messages = false leaves Violation::message empty: a planner scoring thousands of
// infeasible candidates needs the verdict, not the prose.
SafetyReport assess_safety(const Scenario& scenario, const Waypoints& path,
                           bool with_messages = true);


}  // namespace sprout
