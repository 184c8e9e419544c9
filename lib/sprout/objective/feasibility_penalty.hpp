#pragma once
// Infeasibility as a smooth penalty, for optimizers that take no constraints: the squared depth of
// every violation, integrated along the path (check nodes) or summed over waypoints. It is exactly
// 0 on a feasible path, so the surrogate equals the weighted terms there.
#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

// Sum over check nodes of w_k [max(0, R_hard - l_k)^2 + max(0, terrain + R_u - z_k)^2] plus, over
// waypoints, the squared excursion outside the bounds box and the altitude band. Adds its gradient
// into grad when not null. Unweighted: the objective multiplies by
// SurrogateOptions::penalty_weight.
double feasibility_penalty(const Scenario& scenario, const Waypoints& path, Waypoints* grad);

}  // namespace sprout
