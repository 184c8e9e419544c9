#include "sprout/pipeline/refiner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

#include "sprout/base/input_error.hpp"
#include "sprout/base/parallel_for.hpp"
#include "sprout/pipeline/refine_acceptance.hpp"

namespace sprout {
namespace {

using Clock = std::chrono::steady_clock;

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%g %%", 100 * fraction);
  return text;
}

// Refines one candidate into its slots: the refiner proposes, accept_proposal() decides. An
// InputError (the user's to fix) reaches parallel_for, which rethrows it as a sequential loop
// would.
void refine_slot(const Refiner& refiner, const Problem& problem, const Candidate& seed,
                 const RefineBudget& budget, double best, Candidate& kept, RefineReport& report) {
  const auto started = Clock::now();
  RefineProposal proposal;
  try {
    if (stop_requested(budget.control)) {
      proposal.status = "interrupted";
      proposal.message = "not refined: the run was interrupted";
    } else if (budget.within > 0 &&
               seed.evaluation.total > best + budget.within * std::fabs(best)) {
      proposal.status = "skipped";
      proposal.message = "not refined: its Z is more than " + percent(budget.within) +
                         " above the best candidate's";
    } else {
      proposal = refiner.propose(problem, seed, budget);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // E.g. a user's refiner that fails on one candidate: it keeps its seed, the others are not
    // disturbed.
    proposal = RefineProposal{};
    proposal.status = "failure";
    proposal.message = std::string("refinement failed: ") + e.what();
  }
  kept = accept_proposal(problem, seed, proposal, report);
  report.seconds = std::chrono::duration<double>(Clock::now() - started).count();
}

}  // namespace

std::size_t refine_threads(const Refiner& refiner, std::size_t threads, std::size_t candidates) {
  return refiner.thread_safe() ? worker_count(threads, candidates) : 1;
}

RefineResult Refiner::refine(const Problem& problem, const std::vector<Candidate>& candidates,
                             const RefineBudget& budget, std::size_t threads) const {
  const auto started = Clock::now();
  const std::size_t n = candidates.size();
  RefineResult result;
  // Pre-sized and written by index, so that no two threads touch the same element and the
  // order does not depend on which thread finished first.
  result.candidates.resize(n);
  result.reports.resize(n);
  std::mutex progress_mutex;  // the count of finished candidates and their best Z
  std::size_t finished = 0;
  double best = std::numeric_limits<double>::infinity();
  double best_seed = std::numeric_limits<double>::infinity();
  for (const Candidate& c : candidates) best_seed = std::min(best_seed, c.evaluation.total);
  parallel_for(n, refine_threads(*this, threads, n), [&](std::size_t i) {
    refine_slot(*this, problem, candidates[i], budget, best_seed, result.candidates[i],
                result.reports[i]);
    if (budget.control) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      best = std::min(best, result.candidates[i].evaluation.total);
      budget.control->report_stage("refine", ++finished, n, best);
    }
  });
  rank_candidates(result.candidates);
  result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace sprout
