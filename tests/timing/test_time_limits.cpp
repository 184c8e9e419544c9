// --time-limit holds for every seeder and refiner: the whole plan, measured from outside, ends
// within the limit + 10 %. This is a separate binary, run serially by CTest (RUN_SERIAL) so that
// no other test shares the cores; the unit suite itself asserts no timings.
#include <doctest/doctest.h>

#include <chrono>

#include "conformance_registry.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

constexpr double kLimit = 1.0;      // seconds
constexpr double kTolerance = 0.1;  // relative

using test::paper_problem;

// Wall time of a plan whose iteration and evaluation budgets cannot end it first.
double timed_plan(const Problem& problem, const std::string& seeder_name,
                  const std::string& refiner_name, PlanResult& result) {
  const SeederRegistry seeders = sprout::test::conformance_registry();
  const RefinerRegistry refiners = builtin_refiner_registry();
  const auto seeder = seeders.create(seeder_name, seeders.default_options(seeder_name));
  const auto refiner = refiner_name.empty()
                           ? nullptr
                           : refiners.create(refiner_name, refiners.default_options(refiner_name));
  PlanRequest request;
  request.seeding = {1, {10000000, 0, 0}, 5};
  request.refine_budget = {100000000, 0, 0};
  request.time_limit = kLimit;
  const auto started = std::chrono::steady_clock::now();
  result = plan_path(problem, *seeder, refiner.get(), request);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace

TEST_CASE("time limit: every seeder stops within the limit + 10 %") {
  const Problem problem = paper_problem();
  const SeederRegistry seeders = sprout::test::conformance_registry();
  for (const auto& name : seeders.names()) {
    PlanResult result;
    const double seconds = timed_plan(problem, name, "", result);
    CAPTURE(name);
    CAPTURE(seconds);
    MESSAGE(name << ": " << seconds << " s for a limit of " << kLimit << " s");
    CHECK(result.seeding.stop_reason == "time");
    CHECK(seconds <= kLimit * (1 + kTolerance));
  }
}

TEST_CASE("time limit: every refiner, after MSPGPP, ends the plan within the limit + 10 %") {
  const Problem problem = paper_problem();
  const RefinerRegistry refiners = builtin_refiner_registry();
  for (const auto& name : refiners.names()) {
    PlanResult result;
    const double seconds = timed_plan(problem, "mspgpp", name, result);
    CAPTURE(name);
    CAPTURE(seconds);
    MESSAGE("mspgpp + " << name << ": " << seconds << " s for a limit of " << kLimit << " s");
    CHECK(result.found());
    CHECK(seconds <= kLimit * (1 + kTolerance));
  }
}
