#include "sprout/pagmo/path_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sprout/objective/feasibility.hpp"
#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/objective/finite_difference.hpp"
#include "sprout/pagmo/term_bounds.hpp"

namespace sprout::pagmo_adapter {
namespace {

const Problem& checked(const Problem& p) {
  if (!p.objective) throw std::invalid_argument("pagmo problem: the Problem has no objective");
  return p;
}

ConstraintOptions constraint_options(const ProblemOptions& o) {
  if (!(o.constraint_margin >= 0) || !std::isfinite(o.constraint_margin)) {
    throw std::invalid_argument("pagmo problem: constraint_margin must be finite and >= 0");
  }
  ConstraintOptions c;
  c.margin = o.constraint_margin;
  return c;
}

bool is_band_row(ConstraintKind k) {
  return k == ConstraintKind::altitude_min || k == ConstraintKind::altitude_max;
}

}  // namespace

PathModel::PathModel(const Problem& problem, ProblemOptions options)
    : problem_(checked(problem)),
      flat_(problem_.objective, problem_.spline.control_points, problem_.spline.degree),
      all_constraints_(problem_.scenario(), problem_.scenario().evaluation.samples,
                       constraint_options(options)),
      lower_(flat_.lower_bounds()),
      upper_(flat_.upper_bounds()) {
  const Scenario& s = problem_.scenario();
  // Scenario::altitude_of is z itself unless the reference is the terrain and there is terrain
  // (the same rule as the Ipopt refiner's).
  band_in_bounds_ = s.altitude.reference == AltitudeReference::absolute || !s.terrain;
  if (band_in_bounds_) {
    for (std::size_t i = 2; i < lower_.size(); i += 3) {
      lower_[i] = std::max(lower_[i], s.altitude.min);
      upper_[i] = std::min(upper_[i], s.altitude.max);
    }
  }

  // Kept rows, and the x columns each one touches: the control points whose basis functions reach
  // the row's waypoints (the pinned ends excluded). A fixed superset of the non-zeros, as pagmo's
  // sparsity pattern must be.
  const BSplineBasis& basis = flat_.basis();
  const std::size_t m = basis.control_points();
  const std::size_t span = static_cast<std::size_t>(basis.degree()) + 1;
  for (std::size_t r = 0; r < all_constraints_.size(); ++r) {
    const ConstraintInfo& k = all_constraints_.info()[r];
    if (band_in_bounds_ && is_band_row(k.kind)) continue;
    rows_.push_back(r);
    std::vector<std::size_t> cols;
    for (std::size_t q = 0; q < k.waypoint_count; ++q) {
      const std::size_t first = basis.first_column(k.first_waypoint + q);
      for (std::size_t c = first; c < first + span && c < m; ++c) {
        if (c == 0 || c + 1 == m) continue;
        for (std::size_t a = 0; a < 3; ++a) cols.push_back(3 * (c - 1) + a);
      }
    }
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    columns_.push_back(std::move(cols));
  }

  term_bounds_ = feasible_term_bounds(objective(), options.term_bounds);
  total_bound_ = feasible_total_bound(objective(), term_bounds_);
}

void PathModel::constraints(const double* x, double* values, double* jacobian) const {
  const std::size_t n = dimension();
  thread_local std::vector<double> all_values, all_jacobian;
  all_values.resize(all_constraints_.size());
  if (jacobian) all_jacobian.resize(all_constraints_.size() * n);
  flat_.constraints(all_constraints_, x, all_values.data(),
                    jacobian ? all_jacobian.data() : nullptr);
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    values[r] = all_values[rows_[r]];
    if (jacobian) {
      std::copy_n(all_jacobian.data() + rows_[r] * n, n, jacobian + r * n);
    }
  }
}

ExactTerms PathModel::exact(const Waypoints& path) const {
  const Scenario& s = problem_.scenario();
  ExactTerms e;
  e.feasible = assess_safety(s, path, /*with_messages=*/false).feasible;
  // Objective::term_values: a term that throws or returns NaN gives NaN (an unusable path).
  e.values = objective().term_values(path);
  const auto& terms = objective().terms();
  for (std::size_t i = 0; i < terms.size(); ++i)
    e.weighted += terms[i].weight * e.values[i];  // eq. 12
  // As Objective::evaluate: a NaN makes the path unusable rather than cheap.
  e.total =
      e.feasible && !std::isnan(e.weighted) ? e.weighted : std::numeric_limits<double>::infinity();
  return e;
}

SmoothTerms PathModel::smooth(const Waypoints& path, bool gradients) const {
  const Scenario& s = problem_.scenario();
  SmoothTerms out;
  Waypoints g;
  for (const auto& t : objective().terms()) {
    if (gradients) g.assign(path.size(), Vec3::Zero());
    out.values.push_back(term_surrogate(*t.term, s, path, gradients ? &g : nullptr,
                                        objective().surrogate_options()));
    if (gradients) out.gradients.push_back(to_x(g));
  }
  const double weight = objective().surrogate_options().penalty_weight;
  if (gradients) g.assign(path.size(), Vec3::Zero());
  out.penalty = weight * feasibility_penalty(s, path, gradients ? &g : nullptr);
  if (gradients) {
    out.penalty_gradient = to_x(g);
    for (double& v : out.penalty_gradient) v *= weight;
  }
  return out;
}

std::vector<double> PathModel::to_x(const Waypoints& path_gradient) const {
  const BSplineBasis& basis = flat_.basis();
  Waypoints dc(basis.control_points(), Vec3::Zero());
  basis.add_transpose(path_gradient, dc);
  std::vector<double> gx(dimension());
  for (std::size_t i = 1; i + 1 < dc.size(); ++i) {
    for (int a = 0; a < 3; ++a) gx[3 * (i - 1) + static_cast<std::size_t>(a)] = dc[i][a];
  }
  return gx;
}

}  // namespace sprout::pagmo_adapter
