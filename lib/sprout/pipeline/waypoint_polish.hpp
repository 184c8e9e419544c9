#pragma once
// A derivative-free polish of the refined path on the EXACT cost, moving its waypoints, for
// costs that score the waypoints themselves as a path's nodes (SPSO's: J3 at each node only, J2
// per segment, J4 per node, examples/spso_cost.hpp). A gradient solver refines the smooth
// surrogate and stops where the exact cost still has room: at the corners the surrogate rounds
// (SPSO's ground at the nearest pixel against the surrogate's bilinear one) and at structures it
// cannot reach by small steps (SPSO's best paths park spare nodes next to others, so that fewer,
// longer segments cross the bumpy terrain and the danger zones). Two kinds of move:
//   - a coordinate step: one waypoint moved by +-h along x, y or z, h halving from a twentieth of
//     the mean segment down to 1/1280 of it (compass search, Kolda, Lewis & Torczon 2003);
//   - a relocation: one interior waypoint taken out of the path and put back 1 % of the way
//     along another segment, where it changes the path's shape least (collinear, no new turn).
// Each batch of moves is scored at once (a relocation's on several threads) and the cheapest
// feasible one is kept if it lowers Z.
// It needs the waypoints to be free: as many control points as waypoints, so that the clamped
// B-spline's collocation matrix is square and invertible and any waypoints have control points
// (otherwise it does not run and says why).
#include <cstddef>
#include <string>

#include "sprout/base/run_control.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout {

struct PolishResult {
  Candidate candidate;          // the input, or its cheaper feasible polish by exact Z
  double before = 0;            // exact Z of the input
  std::size_t evaluations = 0;  // exact evaluations spent
  std::size_t moves = 0;        // moves kept
  std::string skipped;          // why it did not run; empty when it ran
};

// The evaluations the pipeline gives the polish when the request does not say
// (PlanRequest::polish_evaluations): on SPSO's benchmark the relocations keep paying until
// about then (docs/comparison.md).
inline constexpr std::size_t kDefaultPolishEvaluations = 1000;

// Polishes `path` within `max_evaluations` exact evaluations and `seconds` (0: no limit), both
// checked between batches (a batch is at most (n - 2)^2 evaluations), `threads` at once (0: one
// per core). Deterministic when the budget is evaluations: the result does not depend on
// `threads` (a batch's cheapest move wins, the earliest on a tie). An infeasible input, or
// max_evaluations 0, is returned unchanged; a stop request on `control` ends it as a spent
// budget does.
PolishResult polish_waypoints(const Problem& problem, const Candidate& path,
                              std::size_t max_evaluations, double seconds = 0,
                              std::size_t threads = 1, const RunControl* control = nullptr);

}  // namespace sprout
