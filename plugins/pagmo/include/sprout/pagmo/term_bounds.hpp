#pragma once
// Upper bounds of each cost term over every FEASIBLE path of a scenario: what lets the pagmo
// problem score an infeasible path above every feasible one and still give it a slope
// (path_problem.hpp, docs/pagmo.md "Scoring infeasible paths").
#include <vector>

#include "sprout/objective/objective.hpp"

namespace sprout::pagmo_adapter {

// One bound per term of the objective, in its order, unweighted. A feasible path has N =
// evaluation.samples waypoints inside the box, so, with D the box diagonal and H its height:
//   Z1 (eq. 3)     <= (N-1) D
//   Z2 (eqs. 4-5)  <= h_k (N-1) H
//   Z3 (eqs. 6-8)  <= Z1_max sum_o (1/v_u + L_o)   (per segment and threat C_t <= s_j / v_u and
//                                                   C_d <= L_o s_j: the trapezoid weights sum to
//                                                   s_j)
//   Z4 (eqs. 9-11) <= (N-2) K_t pi / phi_max + (N-1) K_c (pi/2) / theta_max
// A term sprout does not know (one added through Objective::add_term) has no bound it can derive:
// pass `given` with one bound per term then. Throws std::invalid_argument on an unknown term
// without `given`, or when `given` has the wrong size or a negative or non-finite entry.
std::vector<double> feasible_term_bounds(const Objective& objective,
                                         const std::vector<double>& given = {});

// sum_i b_i * bound_i: no feasible path has a larger Z (eq. 12).
double feasible_total_bound(const Objective& objective, const std::vector<double>& term_bounds);

}  // namespace sprout::pagmo_adapter
