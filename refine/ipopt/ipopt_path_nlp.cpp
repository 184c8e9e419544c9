#include "ipopt/ipopt_path_nlp.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

namespace sprout::ipopt {
namespace {

// A point counts as feasible for the "best so far" when no constraint exceeds this; the exact
// evaluation that accept_proposal makes has the final word.
constexpr double kFeasibleSlack = 1e-9;
constexpr const char* kNotFinite =
    "the objective's surrogate or its gradient is not finite (NaN or infinity) at an iterate";

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

PathNlp::PathNlp(const FlatObjective& objective, const PathConstraints& constraints,
                 Formulation formulation, std::vector<double> start, RunLimits limits)
    : objective_(objective),
      constraints_(constraints),
      formulation_(std::move(formulation)),
      jacobian_(constraints, objective.basis(), formulation_.rows),
      start_(std::move(start)),
      limits_(limits) {}

// Every callback runs its body here: an exception must not cross into Ipopt (3.11 would turn it
// into a bare "NonIpopt_Exception_Thrown" and lose the reason), and after a failure the run is
// over, so the remaining callbacks refuse at once.
template <class Body>
bool PathNlp::guarded(const char* callback, Body&& body) {
  if (!fault_.empty()) return false;
  try {
    return body();
  } catch (const std::exception& e) {
    fault_ = std::string(callback) + " threw: " + e.what();
  } catch (...) {
    fault_ = std::string(callback) + " threw an unknown exception";
  }
  return false;
}

bool PathNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                           Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(objective_.dimension());
  m = static_cast<Ipopt::Index>(formulation_.rows.size());
  nnz_jac_g = static_cast<Ipopt::Index>(jacobian_.nonzeros());
  nnz_h_lag = 0;  // limited-memory Hessian
  index_style = C_STYLE;
  return true;
}

bool PathNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                              Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::copy(formulation_.lower.begin(), formulation_.lower.end(), x_l);
  std::copy(formulation_.upper.begin(), formulation_.upper.end(), x_u);
  std::fill(g_l, g_l + m, -1e19);  // nlp_lower_bound_inf: no lower bound
  std::fill(g_u, g_u + m, 0.0);
  return true;
}

bool PathNlp::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z,
                                 Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                                 Ipopt::Number*) {
  if (init_z || init_lambda) return false;  // no multipliers to offer (no warm start)
  if (init_x) std::copy(start_.begin(), start_.end(), x);
  return true;
}

bool PathNlp::same_point(const std::vector<double>& cached, const double* x) const {
  return cached.size() == objective_.dimension() && std::equal(cached.begin(), cached.end(), x);
}

void PathNlp::objective_at(const double* x) {
  if (same_point(f_x_, x)) return;
  f_x_.clear();  // invalid until the evaluation below has succeeded
  f_grad_.resize(objective_.dimension());
  f_value_ = objective_(x, f_grad_.data());
  f_x_.assign(x, x + objective_.dimension());
}

void PathNlp::constraints_at(const double* x) {
  if (same_point(g_x_, x)) return;
  g_x_.clear();
  g_values_.resize(constraints_.size());
  g_blocks_.resize(constraints_.jacobian_size());
  constraints_.evaluate(objective_.path(x), g_values_.data(), g_blocks_.data());
  g_worst_ = -std::numeric_limits<double>::infinity();
  for (const std::size_t c : formulation_.rows) g_worst_ = std::max(g_worst_, g_values_[c]);
  g_x_.assign(x, x + objective_.dimension());
}

// Ipopt relaxes the bounds by bound_relax_factor (1e-8 relative); the box and the band are hard
// limits of the exact model.
void PathNlp::clamp_to_bounds(std::vector<double>& x) const {
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::clamp(x[i], formulation_.lower[i], formulation_.upper[i]);
  }
}

// Called when either half is fresh: a point is a candidate once both halves are known there.
void PathNlp::remember_if_feasible() {
  if (f_x_.empty() || f_x_ != g_x_ || !(g_worst_ <= kFeasibleSlack)) return;
  if (best_x_ && !(f_value_ < best_f_)) return;
  std::vector<double> x = f_x_;
  clamp_to_bounds(x);
  best_x_ = std::move(x);
  best_f_ = f_value_;
}

bool PathNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  ++evaluations_;
  return guarded("the objective", [&] {
    objective_at(x);
    if (!std::isfinite(f_value_) || !all_finite(f_grad_)) {
      fault_ = kNotFinite;
      return false;
    }
    obj_value = f_value_;
    remember_if_feasible();
    return true;
  });
}

bool PathNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  return guarded("the objective's gradient", [&] {
    objective_at(x);
    if (!std::isfinite(f_value_) || !all_finite(f_grad_)) {
      fault_ = kNotFinite;
      return false;
    }
    std::copy(f_grad_.begin(), f_grad_.end(), grad_f);
    return true;
  });
}

bool PathNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  return guarded("the constraints", [&] {
    constraints_at(x);
    if (!all_finite(g_values_) || !all_finite(g_blocks_)) {
      fault_ = "a constraint is not finite at an iterate";
      return false;
    }
    for (std::size_t r = 0; r < formulation_.rows.size(); ++r)
      g[r] = g_values_[formulation_.rows[r]];
    remember_if_feasible();
    return true;
  });
}

bool PathNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                         Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  return guarded("the constraint Jacobian", [&] {
    if (!values) {  // the structure, asked once before the first evaluation
      std::copy(jacobian_.row_indices().begin(), jacobian_.row_indices().end(), iRow);
      std::copy(jacobian_.column_indices().begin(), jacobian_.column_indices().end(), jCol);
      return true;
    }
    constraints_at(x);
    jacobian_.values(g_blocks_.data(), values);
    return true;
  });
}

bool PathNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number,
                                    Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                    Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                    const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = static_cast<std::size_t>(std::max<Ipopt::Index>(iter, 0));
  return fault_.empty() && !should_stop();
}

// The seeds' control points are a least-squares fit of their paths and start infeasible and dearer
// than the seed: a run that has not yet beaten the seed gets a longer patience, or it may stop
// after its first erratic steps with nothing better than the seed.
std::size_t PathNlp::patience() const {
  const std::size_t k = limits_.stall_iterations;
  return best_f_ < limits_.stall_target ? k : limits_.stall_patience_above_target * k;
}

// Ipopt 3.11 has no wall-time limit (max_cpu_time counts CPU time), so the budget is checked here,
// once per iteration. The stall rule exists because the surrogate is only piecewise smooth (a
// segment's node count changes in steps): Ipopt reaches tol = 1e-6 rarely and wanders near the
// optimum for hundreds of iterations, while the best feasible point stops improving long before.
bool PathNlp::should_stop() {
  if (limits_.evaluations > 0 && evaluations_ >= limits_.evaluations) {
    stop_reason_ = StopReason::evaluations;
    stop_message_ = "the evaluation budget (" + std::to_string(limits_.evaluations) + ") is spent";
    return true;
  }
  if (stop_requested(limits_.control)) {
    stop_reason_ = StopReason::interrupted;
    stop_message_ = "the run was interrupted";
    return true;
  }
  if (limits_.seconds > 0) {
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - limits_.started;
    if (spent.count() >= limits_.seconds) {
      stop_reason_ = StopReason::time;
      stop_message_ = "the time budget (" + number_text(limits_.seconds) + " s) is spent";
      return true;
    }
  }
  if (limits_.stall_iterations > 0 && best_x_) {
    if (!stall_reference_ ||
        best_f_ < *stall_reference_ - limits_.stall_tolerance * std::fabs(*stall_reference_)) {
      stall_reference_ = best_f_;
      stall_since_ = iterations_;
    } else if (iterations_ - stall_since_ >= patience()) {
      stop_reason_ = StopReason::stalled;
      stop_message_ = "the best feasible point improved by less than " +
                      number_text(100 * limits_.stall_tolerance) + " % in " +
                      std::to_string(patience()) + " iterations";
      return true;
    }
  }
  return false;
}

void PathNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                                const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                                const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  solver_return_ = status;
  if (x && n == static_cast<Ipopt::Index>(objective_.dimension())) {
    std::vector<double> v(x, x + n);
    clamp_to_bounds(v);
    final_x_ = std::move(v);
  }
}

}  // namespace sprout::ipopt
