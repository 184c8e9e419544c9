#pragma once
// Which of PathConstraints' rows Ipopt sees, and the variable bounds. With an absolute altitude
// reference the band h_min <= z <= h_max of every waypoint is linear in the control points, and a
// clamped B-spline lies in the convex hull of its control points (whose ends, start and target,
// are validated to be in the band): bounding the control points' z by the band keeps every
// waypoint in it, as the box bounds do for the box. That replaces two rows per interior waypoint
// (two thirds of all rows on `paper`) by bounds, and Ipopt's linear solver (MUMPS) pays per row of
// its KKT system, n + 2 m, on every solve. With a terrain reference the band stays as rows.
#include <cstddef>
#include <vector>

#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"

namespace sprout::ipopt {

struct Formulation {
  std::vector<std::size_t> rows;     // indices into PathConstraints, in order
  std::vector<double> lower, upper;  // on x (FlatObjective's layout)
};

Formulation formulate(const FlatObjective& objective, const PathConstraints& constraints);

}  // namespace sprout::ipopt
