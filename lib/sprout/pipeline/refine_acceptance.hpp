#pragma once
// The acceptance stage of refinement, the same for every refiner: each point a refiner proposes
// is scored by exact Z, and the best feasible one replaces its seed only if it is cheaper;
// otherwise the seed stands and the report says why.
#include "sprout/pipeline/refiner.hpp"

namespace sprout {

// Scores every point of `proposal` by the exact objective and takes the cheapest feasible one,
// the earlier in the proposal on a tie; it replaces `seed` only when its exact Z is lower.
// Returns the candidate to keep and fills every field of `report` but `seconds`: the message
// leads with proposal.message, then the verdict ("accepted", or why the seed is kept), then, in
// parentheses, which point was taken when it is not the solver's own answer. A point that is
// not finite, has too few control points or moves the start or the target is never taken. Never
// throws but an InputError: an exact evaluation that throws keeps the seed, status "failure".
Candidate accept_proposal(const Problem& problem, const Candidate& seed,
                          const RefineProposal& proposal, RefineReport& report);

// Sorts candidates by exact Z (feasible first), stable.
void rank_candidates(std::vector<Candidate>& candidates);

}  // namespace sprout
