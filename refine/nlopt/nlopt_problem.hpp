#pragma once
// What the NLopt refiners hand to NLopt for one candidate: the bounds on x and which rows of the
// PathConstraints it sees.
#include <cstddef>
#include <vector>

#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"

namespace sprout::nlopt_detail {

struct NloptBounds {
  std::vector<double> lower, upper;
  // z is narrowed to the altitude band (an absolute band): the altitude rows are then implied.
  bool band_in_bounds = false;
};

// The scenario box on every control point coordinate. When the altitude band is absolute, z is
// narrowed to [h_min, h_max] as well: a clamped B-spline lies in the convex hull of its control
// points, so every waypoint then keeps to the band, and the 2 (N - 2) altitude constraints, two
// thirds of the rows on the paper scenario, need not reach the solver. Every bound is moved
// inwards by 1e-6 m, so that rounding in the spline's weights cannot put a waypoint outside.
NloptBounds nlopt_bounds(const FlatObjective& flat);

// The rows of `constraints` that NLopt is given: all of them but the altitude rows that the
// bounds already imply.
std::vector<std::size_t> nlopt_constraint_rows(const PathConstraints& constraints,
                                               const NloptBounds& bounds);

}  // namespace sprout::nlopt_detail
