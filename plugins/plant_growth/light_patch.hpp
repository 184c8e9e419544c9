#pragma once
// Light patches, sprout's route exploration for plant growth (an extension; docs/algorithms.md).
// Under a canopy, light reaches the ground in patches, and a plant forages for them: it grows
// toward a patch before it grows on toward the open sky. Here a run may be lit first from a patch,
// a point drawn anywhere a node may stand, then from the target (Grower::grow_through); runs lit
// from patches on different sides of the threats reach different routes, including ways round a
// wall of threats that growth toward the target alone never leaves.
#include <functional>
#include <optional>

#include "sprout/base/rng.hpp"
#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::plant_growth {

// A point of the scenario's box, at an altitude inside the altitude band (eq. 4), where
// `may_stand` holds, and from which the start and the target are less than `length_bound` apart
// (|P - S| + |T - P| < length_bound: the informed set of Gammell et al.'s Informed RRT*, a
// spheroid with foci S and T; a path through a point outside it is longer than length_bound).
// Drawn by rejection, at most kTries draws; nullopt when none qualifies.
std::optional<Vec3> draw_light_patch(const Scenario& scenario, double length_bound,
                                     const std::function<bool(const Vec3&)>& may_stand, Rng& rng);
inline constexpr int kLightPatchTries = 64;

}  // namespace sprout::plant_growth
