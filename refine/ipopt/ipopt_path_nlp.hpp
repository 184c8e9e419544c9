#pragma once
// The Ipopt view of one refinement: minimise the surrogate Z over the interior control points
// (FlatObjective) subject to g(path(x)) <= 0 for the rows of PathConstraints that the Formulation
// keeps, and its variable bounds (the box, and an absolute altitude band). Besides answering Ipopt
// it watches the run: it stops it (intermediate_callback returns false) when the budget is spent,
// the best feasible point stalls or a callback failed, and it remembers the best feasible point
// it evaluated, since Ipopt itself only returns its last iterate.
#include <chrono>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ipopt/ipopt_formulation.hpp"
#include "ipopt/ipopt_include.hpp"
#include "ipopt/ipopt_jacobian.hpp"
#include "sprout/base/run_control.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"

namespace sprout::ipopt {

// Why intermediate_callback ended the run.
enum class StopReason { none, evaluations, time, interrupted, stalled };

struct RunLimits {
  std::size_t evaluations = 0;  // eval_f calls; 0: no limit
  double seconds = 0;           // wall time from `started`; 0: no limit
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  const RunControl* control = nullptr;  // a stop request ends the run as the time limit does
  // Stop once the best feasible surrogate value has not fallen by more than stall_tolerance
  // (relative) in stall_iterations iterations; 0: never. Until it is below stall_target (the
  // seed's exact Z: a refinement above it is refused anyway) the patience is
  // stall_patience_above_target times longer.
  std::size_t stall_iterations = 0;
  double stall_tolerance = 1e-3;
  double stall_target = std::numeric_limits<double>::infinity();
  std::size_t stall_patience_above_target = 3;
};

class PathNlp final : public Ipopt::TNLP {
 public:
  // All references must outlive the solve.
  PathNlp(const FlatObjective& objective, const PathConstraints& constraints,
          Formulation formulation, std::vector<double> start, RunLimits limits);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // What the run left behind.
  const std::optional<Ipopt::SolverReturn>& solver_return() const { return solver_return_; }
  const std::optional<std::vector<double>>& final_x() const { return final_x_; }
  const std::optional<std::vector<double>>& best_feasible_x() const { return best_x_; }
  std::size_t evaluations() const { return evaluations_; }
  std::size_t iterations() const { return iterations_; }
  const std::string& fault() const { return fault_; }  // a callback failed: why
  StopReason stop_reason() const { return stop_reason_; }
  const std::string& stop_message() const { return stop_message_; }

 private:
  bool same_point(const std::vector<double>& cached, const double* x) const;
  void objective_at(const double* x);
  void constraints_at(const double* x);
  void remember_if_feasible();
  void clamp_to_bounds(std::vector<double>& x) const;
  bool should_stop();
  std::size_t patience() const;
  template <class Body>
  bool guarded(const char* callback, Body&& body);

  const FlatObjective& objective_;
  const PathConstraints& constraints_;
  Formulation formulation_;
  SparseConstraintJacobian jacobian_;
  std::vector<double> start_;
  RunLimits limits_;

  // The last point each half was evaluated at: Ipopt asks for f and grad f (g and its Jacobian)
  // at the same point in separate calls, and both come from one pass.
  std::vector<double> f_x_, f_grad_;
  double f_value_ = 0;
  std::vector<double> g_x_, g_values_, g_blocks_;
  double g_worst_ = 0;

  std::optional<std::vector<double>> best_x_;
  double best_f_ = 0;
  std::optional<double> stall_reference_;  // best_f_ when it last fell by more than the tolerance
  std::size_t stall_since_ = 0;            // the iteration of that fall
  std::optional<std::vector<double>> final_x_;
  std::optional<Ipopt::SolverReturn> solver_return_;
  std::size_t evaluations_ = 0, iterations_ = 0;
  std::string fault_;
  StopReason stop_reason_ = StopReason::none;
  std::string stop_message_;
};

}  // namespace sprout::ipopt
