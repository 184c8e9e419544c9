// The conformance suite every seeder of the built-in registry must pass (issue: seeder interface).
// A seeder added to register_builtin_seeders() is tested here without further work, and so is
// every pagmo:* seeder when sprout is built with pagmo2 (conformance_registry.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "conformance_registry.hpp"
#include "scenario_fixtures.hpp"
#include "seed_fixtures.hpp"
#include "seeder_verdicts.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/pipeline/seed_recorder.hpp"

using namespace sprout;

namespace {

using test::paper_problem;

SeedResult run(const std::string& name, const Problem& problem, std::uint64_t seed, Budget budget) {
  const SeederRegistry registry = test::conformance_registry();
  return test::seed_for_verdict(*registry.create(name, registry.default_options(name)), problem,
                                seed, budget);
}

Problem walled_in_problem() {
  auto s = std::make_shared<const Scenario>(test::walled_in_scenario());
  return Problem{std::make_shared<const Objective>(s), SplineSpec{}};
}

// doctest runs a test case once per SUBCASE; the 50-iteration run of each seeder is shared.
const SeedResult& cached_run(const std::string& name, const Problem& problem) {
  static std::map<std::string, SeedResult> results;
  auto it = results.find(name);
  if (it == results.end())
    it = results.emplace(name, run(name, problem, 7, Budget{50, 0, 0})).first;
  return it->second;
}

}  // namespace

TEST_CASE("seeder conformance: every built-in seeder") {
  const SeederRegistry registry = test::conformance_registry();
  const Problem problem = paper_problem();
  for (const std::string& name : registry.names()) {
    CAPTURE(name);
    const SeedResult& r = cached_run(name, problem);
    const auto seeder = registry.create(name, registry.default_options(name));
    // Each verdict is empty when its property holds (seeder_verdicts.hpp).
    SUBCASE("finds a feasible path on the paper scenario") {
      CHECK(test::seeder_found_verdict(r) == "");
    }
    SUBCASE("paths have N waypoints from start to target, control points pinned") {
      CHECK(test::seeder_paths_verdict(problem, r) == "");
    }
    SUBCASE("every candidate's control points reproduce its path, which refiners start from") {
      CHECK(test::seeder_control_points_verdict(problem, r) == "");
    }
    SUBCASE("candidates are feasible, at most k, each on a route of its own") {
      CHECK(test::seeder_routes_verdict(problem, r) == "");
    }
    SUBCASE("history has one entry per iteration, never rises and ends at the best") {
      CHECK(test::seeder_history_verdict(r, 50) == "");
    }
    SUBCASE("the same seed gives the same result; another seed another") {
      CHECK(test::seeder_seed_verdict(*seeder, problem, r, Budget{50, 0, 0}) == "");
    }
    SUBCASE("stops at an evaluation budget") {
      CHECK(test::seeder_evaluation_budget_verdict(*seeder, problem) == "");
    }
    SUBCASE("stops at a time budget") {
      CHECK(test::seeder_time_budget_verdict(*seeder, problem) == "");
    }
  }
}

TEST_CASE("seeder conformance: a walled-in target gives no path, not an exception") {
  const SeederRegistry registry = test::conformance_registry();
  const Problem problem = walled_in_problem();
  for (const std::string& name : registry.names()) {
    CAPTURE(name);
    SeedResult r;
    CHECK_NOTHROW(r = run(name, problem, 3, Budget{10, 0, 0}));
    CHECK_FALSE(r.found());
    CHECK(r.iterations == 10);
  }
}

TEST_CASE("seeder registry: unknown names and options are clear errors") {
  const SeederRegistry registry = test::conformance_registry();
  CHECK_THROWS_WITH_AS(registry.info("mspgp"), doctest::Contains("did you mean 'mspgpp'"),
                       InputError);
  OptionValues o = registry.default_options("mspgpp");
  CHECK_THROWS_WITH_AS(o.assign("stepp=3"), doctest::Contains("did you mean 'step'"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("step=-3"), doctest::Contains("must be in"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("branch_age=2.5"), doctest::Contains("whole number"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("smoothing=maybe"), doctest::Contains("on or off"), InputError);
  CHECK_THROWS_AS(o.assign("nonsense"), InputError);
  o.assign("smoothing=off");
  CHECK_FALSE(o.flag("smoothing"));
  o.assign("step=35");
  CHECK(o.real("step") == 35.0);
  // Every option declares a default inside its own range.
  for (const auto& name : registry.names()) {
    for (const auto& spec : registry.info(name).options) {
      CAPTURE(spec.name);
      CHECK(spec.default_value >= spec.min);
      CHECK(spec.default_value <= spec.max);
      CHECK_FALSE(spec.description.empty());
    }
  }
}
