#pragma once
// One NLopt run from one start point, with the guards that Debian's NLopt 2.7.1 needs around it:
// C-style callbacks (no std::function overload), exceptions and non-finite values caught inside
// the callbacks and turned into a forced stop, our own wall-clock and call-count limits (COBYLA
// overruns maxtime), and the best exactly-feasible iterate kept by us (SLSQP can end on a point
// worse than one it visited, or report success with violated constraints).
// No NLopt type appears here: refine/ is the only place that includes nlopt.hpp, and only .cpp
// files do.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "nlopt/nlopt_problem.hpp"
#include "nlopt/stall_watch.hpp"
#include "sprout/base/run_control.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"

namespace sprout::nlopt_detail {

struct NloptSettings {
  std::string algorithm;  // NLopt's name without "NLOPT_", e.g. "LD_SLSQP"
  double xtol_rel = 1e-6;
  double ftol_rel = 1e-9;
  double constraint_tol = 1e-6;         // m (or rad), one per constraint
  double initial_step = 0;              // m; 0 leaves NLopt's default (derivative-free algorithms)
  std::size_t max_objective_calls = 0;  // 0: no limit
  double seconds = 0;                   // 0: no limit
  const RunControl* control = nullptr;  // a stop request ends the run as the time limit does
  // MMA/CCSAQ's tolerance on their inner dual problem; 0 leaves NLopt's 1e-14, which can take
  // seconds per iteration with a few hundred constraints.
  double dual_ftol_rel = 0;
  // Ends the run ("stalled") once the best feasible surrogate value stops improving.
  StallRule stall;
};

struct NloptTask {
  const FlatObjective& flat;
  NloptBounds bounds;
  // Null: minimise the surrogate under the bounds only. Otherwise `rows` of these constraints
  // are one vector-valued inequality constraint g(path(x)) <= 0.
  const PathConstraints* constraints = nullptr;
  std::vector<std::size_t> rows;
  std::vector<double> x0;  // clamped into the bounds before the start
};

struct NloptOutcome {
  // "success", "stopval", "ftol", "xtol", "maxeval", "maxtime", "roundoff_limited",
  // "stalled" (the stall rule; `note` says how), "forced_stop" or "failure".
  std::string status;
  // Set when the objective or the constraints misbehaved (threw, returned NaN/inf): nothing the
  // run produced may be trusted, so the caller keeps the seed.
  std::string fault;
  // A remark on the solver's own end (e.g. NLopt's error text on "failure"); may be empty.
  std::string note;
  std::vector<double> final_x;  // the point NLopt returned
  // The visited point with the lowest surrogate among those whose path is feasible by the exact
  // model, and its exact Z.
  std::optional<std::vector<double>> best_feasible_x;
  double best_feasible_z = 0;
  std::size_t objective_calls = 0;
  std::size_t constraint_calls = 0;
};

// Never throws for a solver failure or a faulty objective (see NloptOutcome); throws
// std::invalid_argument for an unknown algorithm.
NloptOutcome run_nlopt(const NloptSettings& settings, NloptTask task);

}  // namespace sprout::nlopt_detail
