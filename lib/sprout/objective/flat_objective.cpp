#include "sprout/objective/flat_objective.hpp"

#include <algorithm>
#include <stdexcept>

namespace sprout {
namespace {

BSplineBasis make_basis(const Objective& objective, std::size_t control_points, int degree) {
  if (control_points < 3 || control_points < static_cast<std::size_t>(degree) + 1) {
    throw std::invalid_argument("FlatObjective: need at least max(3, degree + 1) control points");
  }
  return BSplineBasis(control_points, degree, objective.scenario().evaluation.samples);
}

}  // namespace

FlatObjective::FlatObjective(std::shared_ptr<const Objective> objective, std::size_t control_points,
                             int degree)
    : objective_(std::move(objective)), basis_(make_basis(*objective_, control_points, degree)) {}

Waypoints FlatObjective::control_points(const double* x) const {
  const std::size_t m = basis_.control_points();
  Waypoints c(m);
  c.front() = objective_->scenario().start;
  c.back() = objective_->scenario().target;
  for (std::size_t i = 1; i + 1 < m; ++i)
    c[i] = Vec3(x[3 * (i - 1)], x[3 * (i - 1) + 1], x[3 * (i - 1) + 2]);
  return c;
}

std::vector<double> FlatObjective::to_vector(const Waypoints& control) const {
  if (control.size() != basis_.control_points()) {
    throw std::invalid_argument("FlatObjective::to_vector: wrong number of control points");
  }
  std::vector<double> x(dimension());
  for (std::size_t i = 1; i + 1 < control.size(); ++i) {
    for (int a = 0; a < 3; ++a) x[3 * (i - 1) + static_cast<std::size_t>(a)] = control[i][a];
  }
  return x;
}

Waypoints FlatObjective::path(const double* x) const {
  return basis_.evaluate(control_points(x));
}

void FlatObjective::to_x_gradient(const Waypoints& path_gradient, double* grad) const {
  Waypoints dc(basis_.control_points(), Vec3::Zero());
  basis_.add_transpose(path_gradient, dc);
  for (std::size_t i = 1; i + 1 < dc.size(); ++i) {
    for (int a = 0; a < 3; ++a) grad[3 * (i - 1) + static_cast<std::size_t>(a)] = dc[i][a];
  }
}

double FlatObjective::operator()(const double* x, double* grad) const {
  const Waypoints w = path(x);
  if (!grad) return objective_->surrogate(w, nullptr);
  Waypoints dw;
  const double z = objective_->surrogate(w, &dw);
  to_x_gradient(dw, grad);
  return z;
}

Evaluation FlatObjective::evaluate(const double* x) const {
  return objective_->evaluate(path(x));
}

std::vector<double> FlatObjective::lower_bounds() const {
  std::vector<double> lo(dimension());
  const Vec3& b = objective_->scenario().bounds.min;
  for (std::size_t i = 0; i < lo.size(); ++i) lo[i] = b[static_cast<int>(i % 3)];
  return lo;
}

std::vector<double> FlatObjective::upper_bounds() const {
  std::vector<double> hi(dimension());
  const Vec3& b = objective_->scenario().bounds.max;
  for (std::size_t i = 0; i < hi.size(); ++i) hi[i] = b[static_cast<int>(i % 3)];
  return hi;
}

void FlatObjective::constraints(const PathConstraints& constraints, const double* x, double* values,
                                double* jacobian) const {
  const Waypoints w = path(x);
  if (!jacobian) {
    constraints.evaluate(w, values, nullptr);
    return;
  }
  thread_local std::vector<double> blocks;
  blocks.resize(constraints.jacobian_size());
  constraints.evaluate(w, values, blocks.data());
  const std::size_t n = dimension();
  const std::size_t m = basis_.control_points();
  const std::size_t span = static_cast<std::size_t>(basis_.degree()) + 1;
  std::fill(jacobian, jacobian + constraints.size() * n, 0.0);
  for (std::size_t c = 0; c < constraints.size(); ++c) {
    const ConstraintInfo& k = constraints.info()[c];
    const double* block = blocks.data() + constraints.jacobian_offset(c);
    double* row = jacobian + c * n;
    for (std::size_t q = 0; q < k.waypoint_count; ++q) {
      const std::size_t i = k.first_waypoint + q;  // waypoint i = sum_c B[i][col] C[col]
      const std::size_t first = basis_.first_column(i);
      const double* weights = basis_.weights(i);
      for (std::size_t s = 0; s < span && first + s < m; ++s) {
        const std::size_t col = first + s;
        if (col == 0 || col + 1 == m || weights[s] == 0) continue;  // pinned ends
        for (int a = 0; a < 3; ++a) {
          row[3 * (col - 1) + static_cast<std::size_t>(a)] +=
              weights[s] * block[3 * q + static_cast<std::size_t>(a)];
        }
      }
    }
  }
}

}  // namespace sprout
