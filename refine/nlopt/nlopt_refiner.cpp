#include "nlopt/nlopt_refiner.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "nlopt/nlopt_run.hpp"
#include "nlopt/size_scaled_budget.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"

namespace sprout {
namespace {

struct Algorithm {
  const char* name;  // NLopt's, without "NLOPT_"
  bool gradient;
  bool constrained;
  const char* description;
  bool slsqp() const { return std::string_view(name) == "LD_SLSQP"; }
  bool ccsa() const {
    return std::string_view(name) == "LD_MMA" || std::string_view(name) == "LD_CCSAQ";
  }
};

constexpr Algorithm kAlgorithms[] = {
    {"LD_SLSQP", true, true,
     "NLopt SLSQP (sequential quadratic programming): the surrogate under the feasibility "
     "constraints"},
    {"LD_MMA", true, true,
     "NLopt MMA (Svanberg's moving asymptotes, CCSA form): the surrogate under the feasibility "
     "constraints"},
    {"LD_CCSAQ", true, true,
     "NLopt CCSAQ (CCSA with quadratic approximations): the surrogate under the feasibility "
     "constraints"},
    {"LD_LBFGS", true, false,
     "NLopt L-BFGS: the surrogate with its smooth penalties, box bounds only"},
    {"LN_COBYLA", false, true,
     "NLopt COBYLA (derivative-free, linear approximations): the surrogate under the feasibility "
     "constraints"},
    {"LN_BOBYQA", false, false,
     "NLopt BOBYQA (derivative-free, quadratic models): the surrogate with its smooth penalties, "
     "box bounds only"},
};

const Algorithm& algorithm_named(const std::string& name) {
  for (const Algorithm& a : kAlgorithms) {
    if (name == a.name) return a;
  }
  throw std::invalid_argument("nlopt_refiner_info: no NLopt refiner for '" + name + "'");
}

// Which options an algorithm has: every one the tolerances, a constrained one the constraints',
// MMA and CCSAQ their dual tolerance, a derivative-free one its first step.
OptionTable<NloptRefinerOptions> options_for(const Algorithm& a) {
  using O = NloptRefinerOptions;
  OptionTable<O> t;
  t.real("xtol_rel", &O::xtol_rel, 0, 1,
         "stop when a step changes every coordinate by less than this, relative")
      .real("ftol_rel", &O::ftol_rel, 0, 1,
            "stop when a step changes the surrogate by less than this, relative")
      .integer("stall_iterations", &O::stall_iterations, 0, 1000000,
               "stop when the best feasible surrogate has not improved by stall_tol_rel in this "
               "many objective calls (0: never)")
      .real("stall_tol_rel", &O::stall_tol_rel, 0, 1,
            "relative improvement of the best feasible surrogate that the stall rule counts");
  if (a.constrained) {
    t.real("margin", &O::margin, 0, 100,
           "extra clearance the constraints demand from threats and terrain, m")
        .real("threat_activation", &O::threat_activation, 0, 1e5,
              "constrain only the threat pairs, terrain and altitude rows of the starting "
              "spline within this of their limit, m")
        .integer("threat_rows", &O::threat_rows, 0, 1000,
                 "threat rows of their own per segment, its nearest; the others share one "
                 "smooth-maximum row (0: a row for every pair)")
        .flag("maneuver_limits", &O::maneuver_limits,
              "also constrain yaw and pitch to the UAV's limits")
        .real("constraint_tol", &O::constraint_tol, 0, 1,
              "violation each constraint may keep at the end, m or rad");
  }
  if (a.ccsa()) {
    t.real("dual_ftol_rel", &O::dual_ftol_rel, 1e-16, 1e-2,
           "relative tolerance of the inner dual problem");
  }
  if (a.slsqp()) {
    t.integer("budget_variables", &O::budget_variables, 0, 100000,
              "above this many variables the evaluation budget shrinks with the cube of their "
              "count (0: never)");
  }
  if (!a.gradient) {
    t.real("initial_step", &O::initial_step, 0.01, 1000,
           "first trial step of each control point coordinate, m");
  }
  return t;
}

std::size_t objective_call_cap(const RefineBudget& b) {
  if (b.evaluations == 0) return b.iterations;
  if (b.iterations == 0) return b.evaluations;
  return std::min(b.evaluations, b.iterations);
}

class NloptRefiner final : public Refiner {
 public:
  NloptRefiner(const Algorithm& algorithm, const NloptRefinerOptions& o) : algorithm_(algorithm) {
    settings_.algorithm = algorithm.name;
    settings_.xtol_rel = o.xtol_rel;
    settings_.ftol_rel = o.ftol_rel;
    settings_.stall = {o.stall_iterations, o.stall_tol_rel};
    if (algorithm.constrained) {
      constraint_options_.margin = o.margin;
      constraint_options_.threat_activation = o.threat_activation;
      constraint_options_.bound_activation = o.threat_activation;
      constraint_options_.threat_rows_per_segment = o.threat_rows;
      constraint_options_.maneuver_limits = o.maneuver_limits;
      settings_.constraint_tol = o.constraint_tol;
    }
    if (algorithm.ccsa()) settings_.dual_ftol_rel = o.dual_ftol_rel;
    if (!algorithm.gradient) settings_.initial_step = o.initial_step;
    if (algorithm.slsqp()) budget_variables_ = o.budget_variables;
  }

  // Everything it touches is its own (the NLopt object, the flat objective, the constraints),
  // so candidates may be refined on several threads at once.
  RefineProposal propose(const Problem& problem, const Candidate& seed,
                         const RefineBudget& budget) const override {
    RefineProposal proposal;
    try {
      // The seed's own spline, however many control points it has: its samples are its path.
      const FlatObjective flat(problem.objective, seed.control_points.size(),
                               problem.spline.degree);
      nlopt_detail::NloptTask task{
          flat, nlopt_detail::nlopt_bounds(flat), nullptr, {}, flat.to_vector(seed.control_points)};
      std::optional<PathConstraints> constraints;
      if (algorithm_.constrained) {
        ConstraintOptions options = constraint_options_;
        // The threats near the spline the solver starts from (the candidate's path).
        options.active_near = flat.path(task.x0.data());
        constraints.emplace(problem.scenario(), problem.scenario().evaluation.samples,
                            std::move(options));
        task.constraints = &*constraints;
        task.rows = nlopt_detail::nlopt_constraint_rows(*constraints, task.bounds);
      }
      nlopt_detail::NloptSettings settings = settings_;
      const std::size_t cap = objective_call_cap(budget);
      settings.max_objective_calls =
          nlopt_detail::size_scaled_calls(cap, flat.dimension(), budget_variables_);
      settings.seconds = budget.seconds;
      settings.control = budget.control;
      const nlopt_detail::NloptOutcome out = nlopt_detail::run_nlopt(settings, std::move(task));
      proposal.status = out.status;
      proposal.iterations = proposal.evaluations = out.objective_calls;
      if (!out.fault.empty()) {
        proposal.message = out.fault;  // nothing the run produced may be trusted
        return proposal;
      }
      proposal.message = out.note;
      if (out.status == "maxeval" && settings.max_objective_calls < cap) {
        proposal.message = "the evaluation budget, " +
                           std::to_string(settings.max_objective_calls) + " calls for " +
                           std::to_string(flat.dimension()) + " variables (budget_variables " +
                           std::to_string(budget_variables_) + "), is spent";
      }
      // NLopt's final point first, then the best feasible point it visited: SLSQP may end on a
      // worse or an infeasible point, a penalty method just inside a threat.
      proposal.points.push_back({flat.control_points(out.final_x.data()), "NLopt's final point"});
      if (out.best_feasible_x) {
        proposal.points.push_back(
            {flat.control_points(out.best_feasible_x->data()), "the best feasible iterate"});
      }
    } catch (const std::exception& e) {
      proposal.points.clear();
      proposal.status = "failure";
      proposal.message = std::string("the refiner could not run: ") + e.what();
    }
    return proposal;
  }

 private:
  const Algorithm& algorithm_;
  nlopt_detail::NloptSettings settings_;
  ConstraintOptions constraint_options_;
  std::size_t budget_variables_ = 0;  // SLSQP's only (size_scaled_budget.hpp)
};

}  // namespace

std::vector<std::string> nlopt_algorithm_names() {
  std::vector<std::string> names;
  for (const Algorithm& a : kAlgorithms) names.emplace_back(a.name);
  return names;
}

OptionTable<NloptRefinerOptions> nlopt_options(const std::string& algorithm) {
  return options_for(algorithm_named(algorithm));
}

RefinerInfo nlopt_refiner_info(const std::string& algorithm) {
  const Algorithm& a = algorithm_named(algorithm);
  std::vector<std::string> capabilities = {a.gradient ? "gradient" : "derivative_free"};
  if (a.constrained) capabilities.emplace_back("constraints");
  const OptionTable<NloptRefinerOptions> table = options_for(a);
  return {std::string("nlopt:") + a.name, a.description, std::move(capabilities), table.specs(),
          [&a, table](const OptionValues& o) -> std::unique_ptr<Refiner> {
            return std::make_unique<NloptRefiner>(a, table.apply(o));
          }};
}

void register_nlopt_refiners(RefinerRegistry& registry) {
  for (const std::string& name : nlopt_algorithm_names()) registry.add(nlopt_refiner_info(name));
}

}  // namespace sprout
