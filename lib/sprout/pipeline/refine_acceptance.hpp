#pragma once
// The acceptance rule every refiner applies: a refined path replaces its seed only if it is
// feasible and its exact Z is lower; otherwise the seed stands and the report says why.
#include <optional>

#include "sprout/pipeline/refiner.hpp"

namespace sprout {

// `refined_controls`: the control points the solver returned (or the best feasible iterate it
// visited), nullopt when it produced nothing usable. Fills report.after/accepted/message and
// returns the candidate to keep.
Candidate accept_refinement(const Problem& problem, const Candidate& seed,
                            const std::optional<Waypoints>& refined_controls, RefineReport& report);

// Sorts candidates by exact Z (feasible first), stable.
void rank_candidates(std::vector<Candidate>& candidates);

}  // namespace sprout
