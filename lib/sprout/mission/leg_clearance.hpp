#pragma once
// How high a mission's legs fly above the ground, measured densely: the vehicle flies the straight
// leg between two mission waypoints, not the check nodes the planner scored, so each leg is sampled
// at least every metre and at least once per terrain cell, ends included.
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

struct LegClearance {
  double metres = 0;          // lowest height above the ground (the terrain, or z = 0 without it)
  Vec3 where = Vec3::Zero();  // the sample where it is lowest
};

// The spacing of the samples: 1 m, or the terrain's cell size where that is finer.
double leg_clearance_step(const Scenario& scenario);

// One entry per leg (points[j] to points[j + 1]). Requires at least 2 points.
std::vector<LegClearance> leg_clearances(const Scenario& scenario, const Waypoints& points);

// The index of the leg with the lowest clearance.
std::size_t lowest_leg(const std::vector<LegClearance>& legs);

}  // namespace sprout
