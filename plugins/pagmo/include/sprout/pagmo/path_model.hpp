#pragma once
// What every copy of the pagmo problem shares: the objective in its flat form (the interior
// B-spline control points), the box, the constraint rows and their sparsity, the term bounds.
// Built once, read-only afterwards, so copies (pagmo copies problems freely) cost a pointer and
// concurrent evaluation needs no lock.
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout::pagmo_adapter {

struct ProblemOptions {
  // Extra clearance of the threat and terrain constraint rows, m. Positive so that pagmo's
  // feasibility (every g <= 0, c_tol 0) implies the exact model's strict l_k > R_hard.
  double constraint_margin = 1e-6;
  // One bound per cost term for the infeasible offset (term_bounds.hpp); empty: derived.
  std::vector<double> term_bounds;
};

// The exact verdict and the unweighted terms of one path (as Objective::evaluate, without the
// report's text).
struct ExactTerms {
  bool feasible = false;
  std::vector<double> values;  // Z_i in the objective's order (NaN only for a faulty term)
  double weighted = 0;         // sum_i b_i Z_i, whether feasible or not
  double total = 0;            // Z (eq. 12): `weighted` when feasible, +inf otherwise
};

// The smooth surrogate, term by term, with gradients in x (dimension() doubles per term).
struct SmoothTerms {
  std::vector<double> values;                  // s_i, unweighted
  std::vector<std::vector<double>> gradients;  // ds_i/dx; empty when not asked for
  double penalty = 0;                          // penalty_weight * feasibility_penalty
  std::vector<double> penalty_gradient;        // its gradient in x; empty when not asked for
};

class PathModel {
 public:
  // Throws std::invalid_argument on a null objective, a spline FlatObjective refuses, or term
  // bounds that cannot be derived (term_bounds.hpp).
  PathModel(const Problem& problem, ProblemOptions options);

  const Problem& problem() const { return problem_; }
  const Objective& objective() const { return *problem_.objective; }
  const FlatObjective& flat() const { return flat_; }
  std::size_t dimension() const { return flat_.dimension(); }
  std::size_t term_count() const { return objective().terms().size(); }

  // The scenario box, narrowed in z to the altitude band when the band is on z itself (an absolute
  // band, or a terrain-relative one without terrain): a clamped B-spline stays in the convex hull
  // of its control points, so every waypoint is then inside the box and the band.
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  bool band_in_bounds() const { return band_in_bounds_; }

  // The inequality constraints g(x) <= 0: threat clearance per (threat, segment), terrain
  // clearance per segment, and the altitude band per interior waypoint unless it is in the
  // bounds. Conservative: g <= 0 implies the exact model finds the path feasible.
  std::size_t constraint_count() const { return rows_.size(); }
  void constraints(const double* x, double* values, double* jacobian) const;  // dense, row-major
  // (row, column) of the non-zeros of constraint row r's gradient, column = x index.
  const std::vector<std::vector<std::size_t>>& constraint_columns() const { return columns_; }

  // Bound on each Z_i over feasible paths, and on Z (term_bounds.hpp).
  const std::vector<double>& term_bounds() const { return term_bounds_; }
  double total_bound() const { return total_bound_; }

  Waypoints path(const double* x) const { return flat_.path(x); }
  ExactTerms exact(const Waypoints& path) const;
  SmoothTerms smooth(const Waypoints& path, bool gradients) const;
  // B^T d(path) restricted to the interior control points: a gradient in x.
  std::vector<double> to_x(const Waypoints& path_gradient) const;

 private:
  Problem problem_;
  FlatObjective flat_;
  PathConstraints all_constraints_;
  std::vector<std::size_t> rows_;  // the rows of all_constraints_ that are kept
  std::vector<std::vector<std::size_t>> columns_;
  std::vector<double> lower_, upper_;
  bool band_in_bounds_ = false;
  std::vector<double> term_bounds_;
  double total_bound_ = 0;
};

}  // namespace sprout::pagmo_adapter
