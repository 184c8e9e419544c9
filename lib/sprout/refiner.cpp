#include "sprout/refiner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <optional>
#include <system_error>
#include <thread>

#include "sprout/input_error.hpp"
#include "sprout/refine_acceptance.hpp"

namespace sprout {
namespace {

using Clock = std::chrono::steady_clock;

// Refines one candidate into its slots. Nothing leaves a worker thread (that would be
// std::terminate): what the caller must see lands in `error`, to be rethrown after the join.
void refine_slot(const Refiner& refiner, const Problem& problem, const Candidate& seed,
                 const RefineBudget& budget, Candidate& kept, RefineReport& report,
                 std::exception_ptr& error) noexcept {
  const auto started = Clock::now();
  try {
    try {
      kept = refiner.refine_one(problem, seed, budget, report);
    } catch (const InputError&) {
      throw;  // the user's to fix, as from a sequential loop
    } catch (const std::exception& e) {
      // E.g. a user's cost term whose exact value() throws on the refined path: this candidate
      // keeps its seed, the others are not disturbed.
      report = RefineReport{};
      report.status = "failure";
      report.message = std::string("refinement failed: ") + e.what() + "; seed kept";
      kept = accept_refinement(problem, seed, std::nullopt, report);
    }
  } catch (...) {
    error = std::current_exception();
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - started).count();
}

}  // namespace

std::size_t refine_threads(const Refiner& refiner, std::size_t threads, std::size_t candidates) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (!refiner.thread_safe()) threads = 1;
  return std::max<std::size_t>(1, std::min(threads, candidates));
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
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};  // after an error nothing new starts, as in a sequential loop
  const auto work = [&] {
    for (std::size_t i = 0; !stop.load() && (i = next.fetch_add(1)) < n;) {
      refine_slot(*this, problem, candidates[i], budget, result.candidates[i], result.reports[i],
                  errors[i]);
      if (errors[i]) stop.store(true);
    }
  };
  // The calling thread works too; with one thread no thread is started at all.
  std::vector<std::thread> helpers;
  const std::size_t count = refine_threads(*this, threads, n);
  helpers.reserve(count - 1);
  for (std::size_t k = 1; k < count; ++k) {
    try {
      helpers.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: fewer do the same work
    }
  }
  work();
  for (auto& t : helpers) t.join();
  // Candidates are taken in index order, so every one before the first that failed has run:
  // the first error in candidate order is the same for every thread count.
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  rank_candidates(result.candidates);
  result.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace sprout
