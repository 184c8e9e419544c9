#pragma once
// Seeds and scenarios shared by the seeder and refiner suites.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "scenario_fixtures.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

namespace sprout::test {

// The paper's box with the target walled in (walled_in_threats).
inline Scenario walled_in_scenario() {
  return parse_scenario(nlohmann::json{{"threats", walled_in_threats()}}, ".");
}

struct Seeds {
  Problem problem;
  std::vector<Candidate> candidates;
  std::vector<double> history;  // best exact Z after each iteration
};

// MSPGPP's candidates (seed 1, 30 iterations, 3 candidates) on a scenario.
inline Seeds mspgpp_seeds(std::shared_ptr<const Scenario> scenario) {
  Problem problem{std::make_shared<const Objective>(std::move(scenario)), SplineSpec{}};
  const SeederRegistry seeders = builtin_seeder_registry();
  SeedResult r = seeders.create("mspgpp", seeders.default_options("mspgpp"))
                     ->seed(problem, SeedRequest{1, Budget{30, 0, 0}, 3});
  return {problem, std::move(r.candidates), std::move(r.history)};
}

// Grown once per test binary: doctest reruns a test case per SUBCASE.
inline const Seeds& paper_seeds() {
  static const Seeds seeds = mspgpp_seeds(paper());
  return seeds;
}

}  // namespace sprout::test
