#pragma once
// Fewer waypoints for a ground station: the planner's N samples thinned to the corners a mission
// needs, then checked with the exact safety evaluation, because a straight leg between two kept
// waypoints may cut a corner that the dense path went around.
#include <optional>

#include "sprout/mission/leg_clearance.hpp"
#include "sprout/objective/feasibility.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

struct ThinnedPath {
  Waypoints points;                        // the first and last waypoints always kept
  std::vector<std::size_t> kept;           // index in the input of each point
  std::size_t restored = 0;                // points put back because a leg broke the safety check
  std::size_t restored_for_clearance = 0;  // put back because a leg flew below min_clearance
  SafetyReport safety;                     // of the thinned polyline, exact (cost-model §5)
  std::vector<LegClearance> legs;          // each thinned leg's height above the ground, dense
};

// Douglas-Peucker in 3-D: every dropped waypoint lies within `tolerance` metres of the leg that
// replaces it. Then, while the thinned polyline breaks a constraint the input path keeps (a hard
// radius, the terrain, the box, the altitude band), the farthest dropped waypoint of the offending
// leg is put back. The result is never less safe than the input. With `min_clearance`, a leg
// that flies lower than that above the ground (leg_clearances, dense) is also a reason to put its
// farthest dropped waypoint back; a leg left below it then is a leg of the input path itself.
// Throws InputError("thin", ...) for a tolerance that is negative or not finite, or a path of
// fewer than 2 points.
ThinnedPath thin_path(const Scenario& scenario, const Waypoints& path, double tolerance,
                      std::optional<double> min_clearance = std::nullopt);

}  // namespace sprout
