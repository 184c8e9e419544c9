#pragma once
// Refiners backed by NLopt's local algorithms, registered as "nlopt:<algorithm>":
//   constrained  (the surrogate under PathConstraints): LD_SLSQP, LD_MMA, LD_CCSAQ, LN_COBYLA;
//   penalty form (the surrogate alone, bounds only):    LD_LBFGS, LN_BOBYQA.
// Each candidate is refined from its own control points (multi-start over all candidates). The
// refiner proposes NLopt's final point and the best exactly-feasible point it visited; the
// pipeline takes the better by exact Z, and only if it is feasible and cheaper than the seed
// (refine_acceptance.hpp).
// Bounds: the scenario box, z narrowed to an absolute altitude band (nlopt_problem.hpp).
// An objective that throws or turns non-finite ends the run with status "failure", the seed kept
// and the reason in the message.
//
// Budget (per candidate): `evaluations` and `iterations` both cap the objective calls (NLopt
// exposes no iteration hook, so an "iteration" is an objective call), SLSQP's cut down for a
// candidate of more than budget_variables variables (size_scaled_budget.hpp); `seconds` is set as
// NLopt's maxtime and also enforced by our own clock in every callback. A report's iterations and
// evaluations both count objective calls.
#include <string>
#include <vector>

#include "sprout/pipeline/option_table.hpp"
#include "sprout/pipeline/refiner.hpp"

namespace sprout {

// What the options of an "nlopt:<algorithm>" refiner set; each algorithm has those of
// nlopt_options() only, and ignores the others.
struct NloptRefinerOptions {
  double xtol_rel = 1e-6;  // stop on a relative step in every coordinate below this
  double ftol_rel = 1e-9;  // stop on a relative change of the surrogate below this
  // The stall rule (stall_watch.hpp): stop once the best feasible surrogate value has not fallen
  // by more than stall_tol_rel (relative) within stall_iterations objective calls; 0: never.
  std::size_t stall_iterations = 0;
  double stall_tol_rel = 1e-4;
  // Constrained algorithms. 0.5 m over the hard radii and the terrain clearance, so that a path
  // meeting the continuous constraints also passes the exact model's node checks.
  double margin = 0.5;
  double threat_activation = 60;  // rows farther than this (m) from the starting spline are dropped
  // Rows of their own per segment for its nearest threats, the rest in one smooth-maximum row
  // (ConstraintOptions::threat_rows_per_segment; 0: a row for every pair).
  std::size_t threat_rows = 4;
  bool maneuver_limits = false;  // also constrain yaw and pitch
  double constraint_tol = 1e-6;  // violation each constraint may keep at the end, m or rad
  // MMA and CCSAQ. NLopt's own 1e-14 can spend seconds on the dual problems of a few hundred
  // constraints: measured on the paper scenario, 1e-8 cut MMA's slowest candidate from 15 s to
  // 0.5 s and left the median Z as it was.
  double dual_ftol_rel = 1e-8;
  // Derivative-free algorithms. NLopt's default first step spans a quarter of the box: far outside
  // the seed's corridor.
  double initial_step = 10;  // m
  // SLSQP. Above this many variables the objective-call budget shrinks with the cube of the
  // variable count (size_scaled_budget.hpp): 120 variables are a 42-point candidate, so every
  // 12- to 24-point candidate keeps the whole budget. 0: the same budget for every size.
  std::size_t budget_variables = 120;
};

// The NLopt algorithms offered, by NLopt's name ("LD_SLSQP", ...), in registration order.
std::vector<std::string> nlopt_algorithm_names();
// The options of "nlopt:<algorithm>": the tolerances and the stall rule, those of the constraints
// for a constrained algorithm, dual_ftol_rel for MMA and CCSAQ, initial_step for a derivative-free
// one, budget_variables for SLSQP. Throws
// std::invalid_argument for an algorithm not offered.
OptionTable<NloptRefinerOptions> nlopt_options(const std::string& algorithm);
// The entry "nlopt:<algorithm>". Throws std::invalid_argument for an algorithm not offered.
RefinerInfo nlopt_refiner_info(const std::string& algorithm);
// Adds every entry of nlopt_algorithm_names().
void register_nlopt_refiners(RefinerRegistry& registry);

}  // namespace sprout
