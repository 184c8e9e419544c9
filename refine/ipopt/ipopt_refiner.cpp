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

std::vector<OptionSpec> ipopt_options() {
  const IpoptRefinerOptions d;
  return {
      {"tol", "Ipopt's convergence tolerance (tol)", OptionKind::real, d.tol, 1e-12, 1},
      {"margin", "extra clearance from threats and terrain in the constraints, m", OptionKind::real,
       d.margin, 0, 1000},
      {"threat_activation",
       "constrain only the threat pairs, terrain and altitude rows within this of their limit "
       "along the seed's path, m",
       OptionKind::real, d.threat_activation, 0, 1e6},
      {"maneuver_limits", "also constrain yaw and pitch to the UAV's limits", OptionKind::boolean,
       d.maneuver_limits ? 1.0 : 0.0, 0, 1},
      {"stall_iterations",
       "stop when the best feasible point has not improved by 0.1 % in this many iterations (0: "
       "never)",
       OptionKind::integer, static_cast<double>(d.stall_iterations), 0, 100000},
  };
}

std::unique_ptr<Refiner> create_from(const OptionValues& o) {
  IpoptRefinerOptions p;
  p.tol = o.real("tol");
  p.margin = o.real("margin");
  p.threat_activation = o.real("threat_activation");
  p.maneuver_limits = o.flag("maneuver_limits");
  p.stall_iterations = static_cast<std::size_t>(o.integer("stall_iterations"));
  return std::make_unique<IpoptRefiner>(p);
}

}  // namespace

RefinerInfo ipopt_info() {
  return {"ipopt",
          "Ipopt's interior-point method on the B-spline control points: surrogate Z with exact "
          "gradients, feasibility as smooth constraints, limited-memory Hessian",
          {"gradient", "constraints"},
          ipopt_options(),
          create_from};
}

}  // namespace sprout::ipopt
