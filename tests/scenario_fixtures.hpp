#pragma once
// Small scenarios for unit tests, built from JSON so that they pass through the real parser.
#include <cmath>
#include <memory>
#include <numbers>

#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout::test {

// A 200 x 200 x 100 box without terrain; start (-20, 3, 50), target (20, 3, 50); `threats` is the
// JSON array of threats. Altitude band [0, 100], so only threats can make a path infeasible.
inline Scenario small_scenario(const nlohmann::json& threats = nlohmann::json::array(),
                               double threat_step = 1.0) {
  nlohmann::json doc = {
      {"bounds", {{"x", {-100, 100}}, {"y", {-100, 100}}, {"z", {0, 100}}}},
      {"start", {-20, 3, 50}},
      {"target", {20, 3, 50}},
      {"altitude", {{"min", 0}, {"max", 100}}},
      {"evaluation", {{"threat_step", threat_step}}},
      {"threats", threats},
  };
  return parse_scenario(doc, ".");
}

// One sphere at (0, 0, 50) with hard radius 1 and danger radius 10.
inline nlohmann::json one_sphere() {
  return nlohmann::json::array(
      {{{"center", {0, 0, 50}}, {"radius", 1}, {"hard_radius", 1}, {"danger_radius", 10}}});
}

// 16 tall cylinders whose hard radii overlap in a ring around the paper's target (850, 750): with
// them, the target is valid (clear itself) but unreachable.
inline nlohmann::json walled_in_threats() {
  nlohmann::json threats = nlohmann::json::array();
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * std::numbers::pi * i / 16;
    threats.push_back({{"shape", "cylinder"},
                       {"center", {850 + 90 * std::cos(a), 750 + 90 * std::sin(a)}},
                       {"radius", 20},
                       {"hard_radius", 30},
                       {"danger_radius", 40}});
  }
  return threats;
}

inline std::shared_ptr<const Scenario> paper() {
  return std::make_shared<const Scenario>(resolve_scenario("paper"));
}

// The paper scenario as a seeder's problem, with the default spline. One shared copy, which
// lives to the end of the program, so that `*paper_problem().objective` may be kept by reference.
inline Problem paper_problem() {
  static const Problem problem{std::make_shared<const Objective>(paper()), SplineSpec{}};
  return problem;
}

}  // namespace sprout::test
