// The conformance suite every refiner of the built-in registry must pass: from MSPGPP seeds it
// returns a feasible path no worse than the best seed, deterministically, within its budget, and a
// faulty objective ends in a clear status with the seed kept, never a crash.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "faulty_term.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

using test::paper_problem;

const std::vector<Candidate>& mspgpp_seeds() {
  static const std::vector<Candidate> seeds = [] {
    const SeederRegistry registry = builtin_seeder_registry();
    const Problem problem = paper_problem();
    return registry.create("mspgpp", registry.default_options("mspgpp"))
        ->seed(problem, SeedRequest{4, Budget{30, 0, 0}, 3})
        .candidates;
  }();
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
  const auto& seeds = mspgpp_seeds();
  REQUIRE_FALSE(seeds.empty());
  REQUIRE_FALSE(registry.names().empty());
  for (const std::string& name : registry.names()) {
    CAPTURE(name);
    const RefineResult r = refine_with(name, problem, seeds);
    REQUIRE(r.reports.size() == seeds.size());
    REQUIRE_FALSE(r.candidates.empty());
    const Candidate& best = r.candidates.front();
    CHECK(best.evaluation.feasible);
    CHECK(best.evaluation.total <= seeds.front().evaluation.total);
    // What it returns is the exact evaluation of its path, with the ends pinned.
    CHECK(best.evaluation.total == doctest::Approx(problem.objective->evaluate(best.path).total));
    CHECK(best.path.front() == problem.scenario().start);
    CHECK((best.path.back() - problem.scenario().target).norm() < 1e-9);
    for (std::size_t i = 0; i < r.reports.size(); ++i) {
      const RefineReport& rep = r.reports[i];
      CHECK(rep.before == seeds[i].evaluation.total);
      CHECK(rep.after <= rep.before);
      CHECK_FALSE(rep.status.empty());
      CHECK_FALSE(rep.message.empty());
    }
    // Deterministic.
    const RefineResult again = refine_with(name, problem, seeds);
    CHECK(again.candidates.front().path == best.path);
    // An evaluation budget holds (a little slack for a line search finishing its step).
    const RefineResult small = refine_with(name, problem, {seeds.front()}, RefineBudget{50, 0, 0});
    CHECK(small.reports.front().evaluations <= 60);
    CHECK(small.candidates.front().evaluation.total <= seeds.front().evaluation.total);
  }
}

TEST_CASE("refiner conformance: a faulty objective keeps the seed and says why") {
  const RefinerRegistry registry = builtin_refiner_registry();
  const auto& seeds = mspgpp_seeds();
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
