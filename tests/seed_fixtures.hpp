#pragma once
// Seeds and scenarios shared by the seeder and refiner suites.
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "builtin_seeders.hpp"
#include "scenario_fixtures.hpp"

namespace sprout::test {

// The paper's box with the target inside a ring of tall cylinders whose hard radii overlap:
// valid (the target itself is clear) but unreachable.
inline Scenario walled_in_scenario() {
  nlohmann::json threats = nlohmann::json::array();
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * std::numbers::pi * i / 16;
    threats.push_back({{"shape", "cylinder"},
                       {"center", {850 + 90 * std::cos(a), 750 + 90 * std::sin(a)}},
                       {"radius", 20},
                       {"hard_radius", 30},
                       {"danger_radius", 40}});
  }
  return parse_scenario(nlohmann::json{{"threats", threats}}, ".");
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
