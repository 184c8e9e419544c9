#pragma once
// The "ipopt" refiner: Ipopt's interior-point method on the B-spline's interior control points,
// minimising the smooth surrogate Z with exact gradients and a limited-memory Hessian, subject to
// feasibility as the smooth constraints g(path) <= 0 of PathConstraints and the scenario's box as
// variable bounds (an absolute altitude band too: ipopt_formulation.hpp). Each candidate is
// solved from its own control points; Ipopt's last iterate and the best feasible point it visits
// are proposed, and the pipeline's acceptance rule decides (feasible and lower exact Z).
#include "sprout/pipeline/option_table.hpp"
#include "sprout/pipeline/refiner.hpp"

namespace sprout::ipopt {

struct IpoptRefinerOptions {
  double tol = 1e-6;              // Ipopt's convergence tolerance
  double margin = 0.5;            // extra clearance from threats and terrain in g, m
  double threat_activation = 60;  // (threat, segment) pairs farther from the seed are dropped, m
  // Rows of their own per segment for its nearest threats, the rest in one smooth-maximum row
  // (ConstraintOptions::threat_rows_per_segment; 0: a row for every pair).
  std::size_t threat_rows = 4;
  bool maneuver_limits = false;  // also constrain yaw and pitch to the UAV's limits
  // Stop when the best feasible point has not improved by 0.1 % in this many iterations (three
  // times as many while it is no cheaper than the seed); 0: run until Ipopt's own test or the
  // budget. The surrogate is only piecewise smooth, so Ipopt seldom meets tol and would otherwise
  // spend the whole evaluation budget (about 2 s on paper) for the last 1 % of Z.
  std::size_t stall_iterations = 6;
};

class IpoptRefiner final : public Refiner {
 public:
  explicit IpoptRefiner(IpoptRefinerOptions options = {});
  // budget.iterations is Ipopt's max_iter (0: 3000); evaluations counts eval_f calls; both and
  // seconds apply per candidate.
  RefineProposal propose(const Problem& problem, const Candidate& seed,
                         const RefineBudget& budget) const override;
  // Every solve takes one process-wide lock (ipopt_solve.hpp: MUMPS is not reentrant), so
  // threads would mostly wait for one another, and plan_path's share of --time-limit per
  // candidate, larger with more threads, would overrun it: refine() runs them one by one.
  bool thread_safe() const override { return false; }
  // Measured on `paper`, seeds 1-6: with the shortcut Ipopt's median Z was 1079.7, without it
  // 1077.1 (docs/refinement.md).
  std::size_t default_shortcut_evaluations() const override { return 0; }

 private:
  IpoptRefinerOptions options_;
};

// The options of "ipopt", on IpoptRefinerOptions (its defaults are theirs).
OptionTable<IpoptRefinerOptions> ipopt_options();
// The registry entry "ipopt".
RefinerInfo ipopt_info();

}  // namespace sprout::ipopt
