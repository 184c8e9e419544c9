#pragma once
// The objective as a function of one flat vector, f(x, grad), for any optimizer: x holds the
// interior control points (x, y, z of control point 1, then 2, ..., M-2) of a clamped B-spline
// whose first and last control points are pinned to the start and the target. The spline is
// sampled at evaluation.samples waypoints, which the objective scores.
#include <memory>
#include <vector>

#include "sprout/objective/objective.hpp"
#include "sprout/objective/path_constraints.hpp"
#include "sprout/path/bspline.hpp"

namespace sprout {

class FlatObjective {
 public:
  // Throws std::invalid_argument unless control_points >= max(3, degree + 1).
  FlatObjective(std::shared_ptr<const Objective> objective, std::size_t control_points,
                int degree = 3);

  std::size_t dimension() const { return 3 * (basis_.control_points() - 2); }
  const BSplineBasis& basis() const { return basis_; }
  const Objective& objective() const { return *objective_; }

  // x <-> control points (the pinned ends included in the Waypoints form).
  Waypoints control_points(const double* x) const;
  std::vector<double> to_vector(const Waypoints& control) const;
  // The N waypoints that x stands for.
  Waypoints path(const double* x) const;

  // The surrogate Z and, when grad is not null, its gradient (dimension() doubles, overwritten):
  // dZ/dx = B^T dZ/dW restricted to the interior control points.
  double operator()(const double* x, double* grad) const;
  // The exact evaluation of path(x).
  Evaluation evaluate(const double* x) const;

  // Box bounds on x from the scenario's bounds: a clamped B-spline lies in the convex hull of its
  // control points, so control points in the box keep every waypoint and check node in the box.
  std::vector<double> lower_bounds() const;
  std::vector<double> upper_bounds() const;

  // Constraints g(path(x)) <= 0 and, when jacobian is not null, their dense Jacobian in x
  // (row-major, constraints.size() rows of dimension() columns, overwritten).
  void constraints(const PathConstraints& constraints, const double* x, double* values,
                   double* jacobian) const;

 private:
  void to_x_gradient(const Waypoints& path_gradient, double* grad) const;
  std::shared_ptr<const Objective> objective_;
  BSplineBasis basis_;
};

}  // namespace sprout
