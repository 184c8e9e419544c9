#include "sprout/scenario/scenario_endpoints.hpp"

namespace sprout {

Vec3 endpoint_point(const Scenario& s, const EndpointPlacement& p) {
  return Vec3(p.x, p.y, p.above_ground ? p.height + s.ground(p.x, p.y) : p.height);
}

void move_endpoints(Scenario& s, const std::optional<EndpointPlacement>& start,
                    const std::optional<EndpointPlacement>& target) {
  Scenario moved = s;  // shares the terrain (a shared_ptr): cheap, and s stays whole on a throw
  if (start) moved.start = endpoint_point(moved, *start);
  if (target) moved.target = endpoint_point(moved, *target);
  // The same checks, in the same words, as a scenario file's endpoints get.
  validate(moved);
  s = std::move(moved);
}

}  // namespace sprout
