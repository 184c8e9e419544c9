#pragma once
// Upper bounds of each cost term over every FEASIBLE path of a scenario: what lets the pagmo
// problem score an infeasible path above every feasible one and still give it a slope
// (path_problem.hpp, docs/pagmo.md "Scoring infeasible paths").
#include <vector>

#include "sprout/objective/objective.hpp"

namespace sprout::pagmo_adapter {

// One bound per term of the objective, in its order, unweighted: each term's own
// CostTerm::feasible_bound (the built-ins' are derived in objective/standard_term_bounds.cpp), or
// `given`, one per term. A term of weight 0 without a bound counts 0: it adds nothing to Z.
// Throws InputError("seeder") for a weighted term without a bound, std::invalid_argument when
// `given` has the wrong size or a negative or non-finite entry.
std::vector<double> feasible_term_bounds(const Objective& objective,
                                         const std::vector<double>& given = {});

// sum_i b_i * bound_i: no feasible path has a larger Z (eq. 12).
double feasible_total_bound(const Objective& objective, const std::vector<double>& term_bounds);

}  // namespace sprout::pagmo_adapter
