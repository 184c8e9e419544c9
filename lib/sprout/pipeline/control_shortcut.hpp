#pragma once
// Shortcutting in control-point space, before a refiner starts: a seeder's path often carries a
// detour that a local solver cannot undo, because straightening it one control point at a time
// crosses a turn limit or a kink of the cost (e.g. SPSO's J4, which jumps by the whole angle as a
// turn passes 45 degrees). Putting a whole run of control points on the segment between two of
// them removes such a detour in one step. It is the shortcutting of sampling-based planners
// (Geraerts & Overmars 2007; OMPL's PathSimplifier::shortcutPath) applied to the B-spline's
// control polygon: a clamped B-spline with collinear control points runs straight there.
#include <cstddef>
#include <vector>

#include "sprout/pipeline/seeder.hpp"

namespace sprout {

struct ShortcutResult {
  Candidate candidate;          // the seed, or its cheapest feasible shortcut by exact Z
  std::size_t evaluations = 0;  // exact evaluations spent
  std::size_t shortcuts = 0;    // spans straightened
};

// Greedy passes over the spans (i, j), j - i >= 2, of the interior-and-end control points,
// longest first: the control points strictly between i and j move onto the segment from i to j,
// evenly spaced, and the change is kept when the path stays feasible and its exact Z drops.
// Passes repeat until one keeps nothing, `max_evaluations` exact evaluations are spent, or
// `seconds` (0: no limit) have passed. The start and the target never move; an infeasible seed
// is returned unchanged. Deterministic: the same seed gives the same shortcut. A stop request
// on `control` ends it as a spent budget does.
ShortcutResult shortcut_control_points(const Problem& problem, const Candidate& seed,
                                       std::size_t max_evaluations, double seconds = 0,
                                       const RunControl* control = nullptr);

// The shortcut of every candidate, `threads` at once (0: one per core), each within its own
// budget; the result does not depend on `threads`.
struct ShortcutStage {
  std::vector<Candidate> candidates;  // in the input order
  std::size_t evaluations = 0;        // exact evaluations, all candidates
  std::size_t shortcuts = 0;          // spans straightened, all candidates
};
ShortcutStage shortcut_candidates(const Problem& problem, const std::vector<Candidate>& seeds,
                                  std::size_t max_evaluations_each, double seconds_each,
                                  std::size_t threads, const RunControl* control = nullptr);

}  // namespace sprout
