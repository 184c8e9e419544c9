#pragma once
// The gradient of a cost term that has none of its own (CostTerm::has_gradient() false): central
// differences of its surrogate, waypoint by waypoint, in parallel. Where the surrogate has a
// kink (a bilinear terrain's cell edge under a waypoint), the central difference gives the mean
// of the slopes on either side, a subgradient, rather than one side's slope.
#include "sprout/objective/cost_term.hpp"

namespace sprout {

// The term's surrogate at `path`; when grad is not null (one entry per waypoint), its gradient is
// ADDED into grad: the term's own when it has one, else central differences with the options'
// step and threads. A term whose surrogate is not finite at a probe point gives no gradient there
// (0): an optimiser cannot use a slope towards +inf.
double term_surrogate(const CostTerm& term, const Scenario& scenario, const Waypoints& path,
                      Waypoints* grad, const SurrogateOptions& options);

// The central-difference gradient of the term's surrogate alone, one entry per waypoint.
Waypoints difference_gradient(const CostTerm& term, const Scenario& scenario, const Waypoints& path,
                              const SurrogateOptions& options);

}  // namespace sprout
