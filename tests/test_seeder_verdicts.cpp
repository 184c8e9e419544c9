// The seeder battery can fail: deliberately broken seeders, each wrapping MSPGPP, must each be
// rejected by the verdict written for its fault (seeder_verdicts.hpp), while MSPGPP itself passes
// the same verdict. Without this, a battery that checks nothing would pass every seeder.
#include <doctest/doctest.h>

#include <algorithm>

#include "scenario_fixtures.hpp"
#include "seeder_verdicts.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

using namespace sprout;

namespace {

// The honest seeder the broken ones start from.
std::unique_ptr<Seeder> honest_mspgpp() {
  const SeederRegistry registry = builtin_seeder_registry();
  return registry.create("mspgpp", registry.default_options("mspgpp"));
}

// Returns its best candidate twice.
class DuplicatingSeeder final : public Seeder {
 public:
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override {
    SeedResult r = honest_mspgpp()->seed(problem, request);
    if (r.found()) r.candidates.insert(r.candidates.begin() + 1, r.candidates.front());
    return r;
  }
};

// Moves its interior control points 2 m up after sampling the path: the path no longer comes
// from them, so a refiner would start from another path than the one ranked.
class DriftingControlPointsSeeder final : public Seeder {
 public:
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override {
    SeedResult r = honest_mspgpp()->seed(problem, request);
    for (Candidate& c : r.candidates) {
      for (std::size_t i = 1; i + 1 < c.control_points.size(); ++i) c.control_points[i].z() += 2;
    }
    return r;
  }
};

// Always seeds its generator with 1, whatever the request says.
class SeedIgnoringSeeder final : public Seeder {
 public:
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override {
    SeedRequest fixed = request;
    fixed.seed = 1;
    return honest_mspgpp()->seed(problem, fixed);
  }
};

// Ignores the evaluation budget (and, to stay quick, runs at most 60 iterations).
class BudgetIgnoringSeeder final : public Seeder {
 public:
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override {
    SeedRequest unlimited = request;
    unlimited.budget.evaluations = 0;
    unlimited.budget.iterations = std::min<std::size_t>(request.budget.iterations, 60);
    return honest_mspgpp()->seed(problem, unlimited);
  }
};

// Ranks its candidates worst first.
class ReversedRankSeeder final : public Seeder {
 public:
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override {
    SeedResult r = honest_mspgpp()->seed(problem, request);
    std::reverse(r.candidates.begin(), r.candidates.end());
    return r;
  }
};

constexpr Budget kVerdictBudget{20, 0, 0};

}  // namespace

TEST_CASE("seeder verdicts: MSPGPP passes what each broken seeder fails") {
  const Problem problem = test::paper_problem();
  const auto honest = honest_mspgpp();
  const SeedResult good = test::seed_for_verdict(*honest, problem, 7, kVerdictBudget);
  REQUIRE(good.candidates.size() >= 2);  // a duplicate and a reversal need two
  CHECK(test::seeder_found_verdict(good) == "");
  CHECK(test::seeder_paths_verdict(problem, good) == "");
  CHECK(test::seeder_routes_verdict(problem, good) == "");
  CHECK(test::seeder_control_points_verdict(problem, good) == "");
  CHECK(test::seeder_history_verdict(good, kVerdictBudget.iterations) == "");
  CHECK(test::seeder_seed_verdict(*honest, problem, good, kVerdictBudget) == "");
  CHECK(test::seeder_evaluation_budget_verdict(*honest, problem) == "");

  SUBCASE("a seeder returning duplicates fails the one-route-each verdict") {
    const DuplicatingSeeder broken;
    const SeedResult r = test::seed_for_verdict(broken, problem, 7, kVerdictBudget);
    CHECK(test::seeder_routes_verdict(problem, r) != "");
  }
  SUBCASE("control points that do not give the path fail the reproduction verdict") {
    const DriftingControlPointsSeeder broken;
    const SeedResult r = test::seed_for_verdict(broken, problem, 7, kVerdictBudget);
    CHECK(test::seeder_control_points_verdict(problem, r) != "");
  }
  SUBCASE("a seeder ignoring its seed fails the seed verdict") {
    const SeedIgnoringSeeder broken;
    const SeedResult r = test::seed_for_verdict(broken, problem, 7, kVerdictBudget);
    CHECK(test::seeder_seed_verdict(broken, problem, r, kVerdictBudget) != "");
  }
  SUBCASE("a seeder ignoring its evaluation budget fails the budget verdict") {
    CHECK(test::seeder_evaluation_budget_verdict(BudgetIgnoringSeeder(), problem) != "");
  }
  SUBCASE("candidates ranked worst first fail the routes verdict") {
    const ReversedRankSeeder broken;
    const SeedResult r = test::seed_for_verdict(broken, problem, 7, kVerdictBudget);
    CHECK(test::seeder_routes_verdict(problem, r) != "");
  }
}
