#pragma once
// Moving a scenario's start or target after it is built (the command line's --start/--target):
// the new point is given as the scenario format gives it, with z absolute or as a height above
// the terrain, and it is checked exactly as the file's start and target are (validate).
#include <optional>

#include "sprout/scenario/scenario.hpp"

namespace sprout {

// An endpoint as the scenario format writes it: [x, y, z], or {"x", "y", "agl"} when
// above_ground (height is then metres above Scenario::ground(x, y)).
struct EndpointPlacement {
  double x = 0, y = 0, height = 0;
  bool above_ground = false;
};

// The point the placement names in this scenario (absolute z).
Vec3 endpoint_point(const Scenario& scenario, const EndpointPlacement& placement);

// Replaces the start and/or the target (an empty optional keeps it), then validates the scenario
// as a file's is validated: an InputError names "start" or "target" and the problem (outside the
// box or the altitude band, in a hard radius, under the terrain, start = target). The scenario is
// unchanged when it throws.
void move_endpoints(Scenario& scenario, const std::optional<EndpointPlacement>& start,
                    const std::optional<EndpointPlacement>& target);

}  // namespace sprout
