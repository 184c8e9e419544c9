#include "ipopt/ipopt_refiner.hpp"

#include <string>

#include "ipopt/ipopt_solve.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"

namespace sprout::ipopt {

IpoptRefiner::IpoptRefiner(IpoptRefinerOptions options) : options_(options) {}

RefineProposal IpoptRefiner::propose(const Problem& problem, const Candidate& seed,
                                     const RefineBudget& budget) const {
  const Scenario& s = problem.scenario();
  const std::size_t m = seed.control_points.size();
  const int degree = problem.spline.degree;
  RefineProposal proposal;
  if (m < 3 || m < static_cast<std::size_t>(degree) + 1) {
    proposal.status = "failure";
    proposal.message = "the candidate has " + std::to_string(m) +
                       " control points, too few for a degree-" + std::to_string(degree) +
                       " B-spline";
    return proposal;
  }
  const FlatObjective flat(problem.objective, m, degree);

  ConstraintOptions c;
  c.margin = options_.margin;
  c.threat_activation = options_.threat_activation;
  c.bound_activation = options_.threat_activation;
  c.threat_rows_per_segment = options_.threat_rows;
  c.maneuver_limits = options_.maneuver_limits;
  // The threat pairs near the seed's own path: far pairs cannot become active in a local
  // refinement, and dropping them keeps the problem small.
  c.active_near = seed.path.size() == s.evaluation.samples
                      ? seed.path
                      : flat.basis().evaluate(seed.control_points);
  const PathConstraints constraints(s, s.evaluation.samples, std::move(c));

  SolveSettings settings;
  settings.tol = options_.tol;
  settings.max_iter = budget.iterations > 0 ? budget.iterations : 3000;
  settings.max_evaluations = budget.evaluations;
  settings.max_seconds = budget.seconds;
  settings.control = budget.control;
  settings.stall_iterations = options_.stall_iterations;
  settings.seed_z = seed.evaluation.total;
  const SolveOutcome outcome =
      solve(flat, constraints, flat.to_vector(seed.control_points), settings);
  proposal.status = outcome.status;
  proposal.message = outcome.message;
  proposal.iterations = outcome.iterations;
  proposal.evaluations = outcome.evaluations;
  if (outcome.failed) return proposal;  // a callback failed: no point may be trusted
  // Ipopt returns its last iterate, which may be infeasible (stopped early) or worse than a
  // feasible point it passed through: both are offered, the last iterate first, so that when
  // neither is feasible the report says why the last one was refused.
  if (outcome.final_x)
    proposal.points.push_back({flat.control_points(outcome.final_x->data()), ""});
  if (outcome.best_feasible) {
    proposal.points.push_back({flat.control_points(outcome.best_feasible->data()), ""});
  }
  return proposal;
}

namespace {

std::unique_ptr<Refiner> create_from(const OptionValues& o) {
  return std::make_unique<IpoptRefiner>(ipopt_options().apply(o));
}

}  // namespace

OptionTable<IpoptRefinerOptions> ipopt_options() {
  using O = IpoptRefinerOptions;
  OptionTable<O> t;
  t.real("tol", &O::tol, 1e-12, 1, "Ipopt's convergence tolerance (tol)")
      .real("margin", &O::margin, 0, 1000,
            "extra clearance from threats and terrain in the constraints, m")
      .real("threat_activation", &O::threat_activation, 0, 1e6,
            "constrain only the threat pairs, terrain and altitude rows within this of their limit "
            "along the seed's path, m")
      .integer("threat_rows", &O::threat_rows, 0, 1000,
               "threat rows of their own per segment, its nearest; the others share one "
               "smooth-maximum row (0: a row for every pair)")
      .flag("maneuver_limits", &O::maneuver_limits,
            "also constrain yaw and pitch to the UAV's limits")
      .integer("stall_iterations", &O::stall_iterations, 0, 100000,
               "stop when the best feasible point has not improved by 0.1 % in this many "
               "iterations (0: never)");
  return t;
}

RefinerInfo ipopt_info() {
  return {"ipopt",
          "Ipopt's interior-point method on the B-spline control points: surrogate Z with exact "
          "gradients, feasibility as smooth constraints, limited-memory Hessian",
          {"gradient", "constraints"},
          ipopt_options().specs(),
          create_from};
}

}  // namespace sprout::ipopt
