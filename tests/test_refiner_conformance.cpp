// The conformance suite every refiner of the built-in registry must pass: from MSPGPP seeds it
// returns a feasible path, deterministically, within its budget, lowers the median best Z by a
// stated amount (a no-op cannot), and a faulty objective ends in a clear status with the seed
// kept, never a crash. test_refiner_verdicts.cpp shows that each verdict rejects a broken refiner.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "faulty_term.hpp"
#include "refiner_verdicts.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

using test::paper_problem;

// MSPGPP's best candidate of each of three seedings (refiner_verdicts.hpp), grown once.
const std::vector<Candidate>& gain_seeds() {
  static const std::vector<Candidate> seeds = test::gain_verdict_seeds(paper_problem());
  return seeds;
}

RefineResult refine_with(const std::string& name, const Problem& problem,
                         const std::vector<Candidate>& seeds, RefineBudget budget = {}) {
  const RefinerRegistry registry = builtin_refiner_registry();
  return registry.create(name, registry.default_options(name))->refine(problem, seeds, budget);
}

using test::FaultyTerm;

}  // namespace

TEST_CASE("refiner conformance: every built-in refiner") {
  const RefinerRegistry registry = builtin_refiner_registry();
  const Problem problem = paper_problem();
  const auto& seeds = gain_seeds();
  REQUIRE(seeds.size() == 3);
  REQUIRE_FALSE(registry.names().empty());
  // Each verdict is empty when its property holds (refiner_verdicts.hpp).
  for (const std::string& name : registry.names()) {
    CAPTURE(name);
    const auto refiner = registry.create(name, registry.default_options(name));
    const RefineResult r = refiner->refine(problem, seeds, RefineBudget{});
    CHECK(test::refiner_contract_verdict(problem, seeds, r) == "");
    // A real gain: a refiner that does nothing, or whose proposals are all refused, gains 0.
    const auto& capabilities = registry.info(name).capabilities;
    const bool derivative_free = std::find(capabilities.begin(), capabilities.end(),
                                           "derivative_free") != capabilities.end();
    const double gain = test::refiner_median_gain(r);
    MESSAGE(name << ": median best Z " << 100 * gain << " % lower");
    CHECK(test::refiner_gain_verdict(gain, derivative_free ? test::kDerivativeFreeRefinerMinGain
                                                           : test::kGradientRefinerMinGain) == "");
    CHECK(test::refiner_determinism_verdict(r, refiner->refine(problem, seeds, RefineBudget{})) ==
          "");
    CHECK(test::refiner_budget_verdict(*refiner, problem, seeds.front()) == "");
  }
}

TEST_CASE("refiner conformance: a faulty objective keeps the seed and says why") {
  const RefinerRegistry registry = builtin_refiner_registry();
  const auto& seeds = gain_seeds();
  for (bool throws : {true, false}) {
    auto objective = std::make_shared<Objective>(test::paper());
    objective->add_term(std::make_shared<FaultyTerm>(throws), 1.0);
    const Problem problem{objective, SplineSpec{}};
    for (const std::string& name : registry.names()) {
      CAPTURE(name);
      CAPTURE(throws);
      RefineResult r;
      CHECK_NOTHROW(r = refine_with(name, problem, {seeds.front()}));
      REQUIRE(r.reports.size() == 1);
      CHECK_FALSE(r.reports.front().accepted);
      CHECK_FALSE(r.reports.front().message.empty());
      REQUIRE(r.candidates.size() == 1);
      CHECK(r.candidates.front().path == seeds.front().path);
    }
  }
}
