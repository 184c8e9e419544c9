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
#include "sprout/base/input_error.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/pipeline/seed_recorder.hpp"

using namespace sprout;

namespace {

using test::paper_problem;

SeedResult run(const std::string& name, const Problem& problem, std::uint64_t seed, Budget budget) {
  const SeederRegistry registry = test::conformance_registry();
  return registry.create(name, registry.default_options(name))
      ->seed(problem, SeedRequest{seed, budget, 5});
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
  const Scenario& s = problem.scenario();
  for (const std::string& name : registry.names()) {
    CAPTURE(name);
    const SeedResult& r = cached_run(name, problem);

    SUBCASE("finds a feasible path on the paper scenario") {
      REQUIRE(r.found());
      CHECK(r.candidates.front().evaluation.feasible);
      CHECK(std::isfinite(r.candidates.front().evaluation.total));
    }
    SUBCASE("paths have N waypoints from start to target, control points pinned") {
      for (const auto& c : r.candidates) {
        CHECK(c.path.size() == s.evaluation.samples);
        CHECK(c.path.front() == s.start);
        CHECK((c.path.back() - s.target).norm() < 1e-9);
        CHECK(c.control_points.size() >= problem.spline.control_points);
        CHECK((c.control_points.front() - s.start).norm() < 1e-9);
        CHECK((c.control_points.back() - s.target).norm() < 1e-9);
        // The candidate's evaluation is the exact one of its path.
        CHECK(c.evaluation.total == doctest::Approx(problem.objective->evaluate(c.path).total));
      }
    }
    SUBCASE("every candidate's control points reproduce its path, which refiners start from") {
      for (const auto& c : r.candidates) {
        const Waypoints sampled =
            BSplineBasis(c.control_points.size(), problem.spline.degree, s.evaluation.samples)
                .evaluate(c.control_points);
        double deviation = 0;
        for (std::size_t i = 0; i < sampled.size(); ++i) {
          deviation = std::max(deviation, (sampled[i] - c.path[i]).norm());
        }
        const Evaluation e = problem.objective->evaluate(sampled);
        CAPTURE(c.control_points.size());
        CHECK(deviation < 1e-9);
        REQUIRE(e.feasible);
        CHECK(std::fabs(e.total - c.evaluation.total) <= 1e-9 * c.evaluation.total);
      }
    }
    SUBCASE("candidates are feasible, at most k, each on a route of its own") {
      CHECK(r.candidates.size() <= 5);
      for (std::size_t i = 0; i < r.candidates.size(); ++i) {
        CHECK(r.candidates[i].evaluation.feasible);
        CHECK(r.candidates[i].route == route_of(s, r.candidates[i].path));
        for (std::size_t j = i + 1; j < r.candidates.size(); ++j) {
          CHECK(r.candidates[i].route != r.candidates[j].route);
        }
      }
    }
    SUBCASE("history has one entry per iteration and ends at the best") {
      CHECK(r.iterations == 50);
      REQUIRE(r.history.size() == r.iterations);
      if (r.found()) CHECK(r.history.back() == r.candidates.front().evaluation.total);
    }
    SUBCASE("the same seed gives the same result; another seed another") {
      const SeedResult again = run(name, problem, 7, Budget{50, 0, 0});
      REQUIRE(again.candidates.size() == r.candidates.size());
      for (std::size_t i = 0; i < r.candidates.size(); ++i) {
        CHECK(again.candidates[i].path == r.candidates[i].path);
      }
      CHECK(again.history == r.history);
      CHECK(again.evaluations == r.evaluations);
      const SeedResult other = run(name, problem, 8, Budget{50, 0, 0});
      REQUIRE(other.found());
      CHECK(other.candidates.front().path != r.candidates.front().path);
    }
    SUBCASE("stops at an evaluation budget") {
      const SeedResult b = run(name, problem, 7, Budget{100000, 40, 0});
      CHECK(b.stop_reason == "evaluations");
      CHECK(b.evaluations >= 40);
      // It may finish the iteration it was in, never start another.
      const double per_iteration =
          static_cast<double>(b.evaluations) / static_cast<double>(b.iterations);
      CHECK(static_cast<double>(b.evaluations) < 40 + per_iteration + 2);
    }
    SUBCASE("stops at a time budget") {
      const SeedResult b = run(name, problem, 7, Budget{100000000, 0, 0.05});
      CHECK(b.stop_reason == "time");
      CHECK(b.iterations < 100000000);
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
  CHECK_THROWS_WITH_AS(o.assign("smoothing=maybe"), doctest::Contains("true or false"), InputError);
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
