#pragma once
// The refiner conformance battery as functions: each gives a verdict, empty when the property
// holds, else what is wrong. test_refiner_conformance.cpp runs them on every registered refiner,
// test_refiner_verdicts.cpp on deliberately broken ones, which each must fail one.
//
// refine() keeps a seed unless a proposal is feasible and cheaper (refine_acceptance.hpp), so
// "never worse than the seed" holds for any refiner, even one that does nothing. What tells a
// refiner from a no-op is the gain verdict: a stated drop of the median best Z.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "sprout/pipeline/refiner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

namespace sprout::test {

// The least drop of the median best Z from MSPGPP seeds of `paper` that a refiner must show.
// docs/refinement.md (Measured) gives, from 200-iteration seeds, 7.1-7.6 % for the gradient
// algorithms (SLSQP, MMA, CCSAQ, LBFGS), 7.0 % for Ipopt, 7.1 % for COBYLA and 5.0 % for BOBYQA;
// from 50-iteration seeds, 9 %. The battery's seeds grow for 30 iterations, so they are no
// better than those and leave at least as much to gain. Half the least measured gain of each kind
// is the bound: a refiner that works clears it with room for noise between seeds (the doc's
// ratios move by about 5 % between runs); a no-op, or one whose proposals are all refused, gains 0.
constexpr double kGradientRefinerMinGain = 0.035;        // half of 7.0 %
constexpr double kDerivativeFreeRefinerMinGain = 0.025;  // half of BOBYQA's 5.0 %

// MSPGPP's best candidate (k = 1) of each of three seedings of `problem`, 30 iterations each.
inline std::vector<Candidate> gain_verdict_seeds(const Problem& problem) {
  const SeederRegistry registry = builtin_seeder_registry();
  const auto mspgpp = registry.create("mspgpp", registry.default_options("mspgpp"));
  std::vector<Candidate> best;
  for (std::uint64_t seed : {1, 2, 3}) {
    SeedResult r = mspgpp->seed(problem, SeedRequest{seed, Budget{30, 0, 0}, 1});
    if (r.found()) best.push_back(r.candidates.front());
  }
  return best;
}

inline double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  if (n == 0) return std::nan("");
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The median, over the seedings, of 1 - (best Z after) / (best Z before), from the reports of a
// refine() of gain_verdict_seeds: with one candidate per seeding, its refinement is the
// seeding's best after.
inline double refiner_median_gain(const RefineResult& r) {
  std::vector<double> gains;
  for (const RefineReport& report : r.reports) gains.push_back(1 - report.after / report.before);
  return median_of(gains);
}

inline std::string refiner_gain_verdict(double median_gain, double min_gain) {
  if (median_gain >= min_gain) return {};
  std::ostringstream why;
  why << "median best Z lowered by " << 100 * median_gain << " %, less than " << 100 * min_gain
      << " %";
  return why.str();
}

// One report per seed in order, the seed's Z as `before`, `after` the kept path's Z; the best
// returned is feasible, its evaluation exact (1e-9), its ends pinned.
inline std::string refiner_contract_verdict(const Problem& problem,
                                            const std::vector<Candidate>& seeds,
                                            const RefineResult& r) {
  if (r.reports.size() != seeds.size() || r.candidates.size() != seeds.size())
    return "not one report and one candidate per seed";
  const Candidate& best = r.candidates.front();
  if (!best.evaluation.feasible) return "the best returned is infeasible";
  const double exact = problem.objective->evaluate(best.path).total;
  if (!(std::fabs(exact - best.evaluation.total) <= 1e-9 * exact))
    return "the best's evaluation is not its path's exact Z";
  if (best.path.front() != problem.scenario().start ||
      (best.path.back() - problem.scenario().target).norm() >= 1e-9)
    return "the best does not run from start to target";
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const RefineReport& rep = r.reports[i];
    if (rep.before != seeds[i].evaluation.total) return "a report's before is not its seed's Z";
    if (rep.after > rep.before) return "a report's after is above its before";
    if (rep.status.empty() || rep.message.empty()) return "a report without status or message";
  }
  for (std::size_t i = 1; i < r.candidates.size(); ++i) {
    if (r.candidates[i].evaluation.total < r.candidates[i - 1].evaluation.total)
      return "candidates not ranked best first";
  }
  return {};
}

// The same seeds give the same path.
inline std::string refiner_determinism_verdict(const RefineResult& a, const RefineResult& b) {
  if (a.candidates.empty() || b.candidates.empty()) return "nothing returned";
  return a.candidates.front().path == b.candidates.front().path ? "" : "two runs differ";
}

// An evaluation budget of 50 holds, with 10 evaluations of slack for a line search finishing its
// step, and the seed is never made worse under it.
inline std::string refiner_budget_verdict(const Refiner& refiner, const Problem& problem,
                                          const Candidate& seed) {
  const RefineResult small = refiner.refine(problem, {seed}, RefineBudget{50, 0, 0});
  const std::size_t used = small.reports.front().evaluations;
  if (used > 60) return std::to_string(used) + " evaluations for a budget of 50";
  if (small.candidates.front().evaluation.total > seed.evaluation.total) return "worse than seed";
  return {};
}

}  // namespace sprout::test
