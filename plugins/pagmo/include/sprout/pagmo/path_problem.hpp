#pragma once
// sprout's path problem as a pagmo2 user-defined problem (UDP). The decision vector is the
// interior control points of the clamped B-spline that carries a path (x, y, z of control point 1,
// then 2, ..., M-2: FlatObjective's layout); the bounds are the scenario box (path_model.hpp).
//
// Four forms of the same problem (docs/pagmo.md):
//   penalty                  [Z]: exact Z (eq. 12) when feasible; an infeasible path scores
//                            F + 1 + surrogate, F the bound on every feasible Z (term_bounds.hpp),
//                            so it ranks below every feasible path and still has a slope. For
//                            pagmo's unconstrained algorithms (CMA-ES, DE, SADE, PSO, GWO, ABC).
//   constrained              [sum b_i Z_i, g_1..g_m]: the exact weighted terms (finite for any
//                            path) and the inequality constraints g <= 0 (clearance from threats
//                            and terrain, the altitude band), for pagmo's constrained algorithms.
//   multi_objective          [Z_1..Z_T, g_1..g_m]: the unweighted terms with the same constraints.
//   multi_objective_penalty  [Z_1..Z_T]: Z_i when feasible, else F_i + 1 + s_i + penalty, for
//                            NSGA-II and MOEA/D, which take no constraints: every feasible path
//                            dominates every infeasible one.
// Gradients come from the smooth surrogate (FlatObjective, docs/cost-model.md) and the analytic
// constraint Jacobian, with a fixed sparsity pattern.
//
// Thread safety: constant. Every copy shares one immutable PathModel; the objective, the terrain
// and the constraints are const and keep their scratch space thread_local, so fitness() and
// gradient() may run concurrently on one object (tests/pagmo/test_path_problem.cpp checks it).
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include <memory>
#include <string>
#include <utility>

#include "sprout/pagmo/path_model.hpp"

namespace sprout::pagmo_adapter {

// The score of a path a user's cost term could not price (it threw or returned NaN): worse than
// any other path, and finite, so that pagmo's arithmetic goes on.
inline constexpr double kUnusableScore = 1e30;

enum class Form { penalty, constrained, multi_objective, multi_objective_penalty };
const char* to_string(Form form);

class PathProblem {
 public:
  // The built-in `paper` scenario in the penalty form (pagmo requires a default constructor).
  PathProblem();
  // Throws std::invalid_argument as PathModel does.
  explicit PathProblem(const Problem& problem, Form form = Form::penalty,
                       ProblemOptions options = {});

  // The pagmo UDP interface.
  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
  pagmo::vector_double::size_type get_nobj() const;
  pagmo::vector_double::size_type get_nic() const;
  pagmo::vector_double gradient(const pagmo::vector_double& x) const;
  bool has_gradient() const { return true; }
  pagmo::sparsity_pattern gradient_sparsity() const;
  bool has_gradient_sparsity() const { return true; }
  std::string get_name() const;
  std::string get_extra_info() const;
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }

  // sprout's side.
  Form form() const { return form_; }
  const PathModel& model() const { return *model_; }
  // The same problem in another form, sharing the model.
  PathProblem with_form(Form form) const;
  Waypoints control_points(const pagmo::vector_double& x) const;
  pagmo::vector_double to_x(const Waypoints& control_points) const;
  // The penalty form's score of a path: Z when feasible, else F + 1 + surrogate.
  double penalty_score(const Waypoints& path) const;
  // The penalty form's score of an infeasible path (F + 1 + surrogate).
  double infeasible_score(const Waypoints& path) const;
  // multi_objective_penalty's objectives for a path.
  pagmo::vector_double penalty_objectives(const Waypoints& path) const;

 private:
  PathProblem(std::shared_ptr<const PathModel> model, Form form);
  void check_size(const pagmo::vector_double& x) const;
  std::shared_ptr<const PathModel> model_;
  Form form_ = Form::penalty;
};

}  // namespace sprout::pagmo_adapter
