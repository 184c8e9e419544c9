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
// exposes no iteration hook, so an "iteration" is an objective call); `seconds` is set as NLopt's
// maxtime and also enforced by our own clock in every callback. A report's iterations and
// evaluations both count objective calls.
#include <string>
#include <vector>

#include "sprout/pipeline/refiner.hpp"

namespace sprout {

// The NLopt algorithms offered, by NLopt's name ("LD_SLSQP", ...), in registration order.
std::vector<std::string> nlopt_algorithm_names();
// The entry "nlopt:<algorithm>". Throws std::invalid_argument for an algorithm not offered.
RefinerInfo nlopt_refiner_info(const std::string& algorithm);
// Adds every entry of nlopt_algorithm_names().
void register_nlopt_refiners(RefinerRegistry& registry);

}  // namespace sprout
