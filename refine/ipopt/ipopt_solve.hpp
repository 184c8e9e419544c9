#pragma once
// One Ipopt solve from one starting point, with every trap of Debian's Ipopt 3.11 handled: no
// output at all (stdout carries the CLI's JSON), a fresh IpoptApplication each time, one solve at
// a time in the process (MUMPS's sequential build is not reentrant), a wall-time budget checked
// from the intermediate callback. No Ipopt header here.
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sprout/base/run_control.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/path_constraints.hpp"

namespace sprout::ipopt {

struct SolveSettings {
  double tol = 1e-6;
  std::size_t max_iter = 3000;
  std::size_t max_evaluations = 0;      // eval_f calls; 0: no limit
  double max_seconds = 0;               // wall time of the solve itself; 0: no limit
  const RunControl* control = nullptr;  // a stop request ends the solve at its next iteration
  // Stop when the best feasible surrogate value has not fallen by 0.1 % in this many iterations
  // (status "stalled"), three times as many while it is not below seed_z; 0: never.
  std::size_t stall_iterations = 0;
  double seed_z = std::numeric_limits<double>::infinity();  // the seed's exact Z, to beat
};

struct SolveOutcome {
  // "success", "max_iter", "stopped_by_callback" (a budget), "stalled", ..., "failure"
  std::string status;
  std::string message;  // why it stopped, when that is not plain success
  bool failed = false;  // a callback failed (the objective threw or gave NaN): trust no point
  std::optional<std::vector<double>> final_x;        // Ipopt's last iterate
  std::optional<std::vector<double>> best_feasible;  // the lowest-surrogate feasible point seen
  std::size_t iterations = 0, evaluations = 0;
};

// Never throws.
SolveOutcome solve(const FlatObjective& objective, const PathConstraints& constraints,
                   const std::vector<double>& start, const SolveSettings& settings);

}  // namespace sprout::ipopt
