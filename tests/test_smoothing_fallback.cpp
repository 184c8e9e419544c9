// The smoothing's fallback cascade (docs/algorithms.md, *Smoothing*): only when no smoothed path
// of the whole seeding is feasible are grown paths fitted with 2x, then 4x the control points,
// then taken raw. Tested where the cascade must and must not run: a wall with one narrow gap, far
// off the start-target line, and candidates of 4 control points (one cubic Bezier piece), which
// cannot bend through the gap for most grown paths.
#include <doctest/doctest.h>

#include "sprout/io/scenario_io.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

using namespace sprout;

namespace {

// A 1 km box; start (50, 500), target (950, 500) at 100 m; a wall of cylinders (hard radius 20 m,
// every 25 m) along x = 500 with a gap of 60 m clear round y = 800.
Problem narrow_gap_problem(std::size_t control_points) {
  nlohmann::json threats = nlohmann::json::array();
  for (int y = 0; y <= 1000; y += 25) {
    if (std::abs(y - 800) <= 30) continue;
    threats.push_back({{"shape", "cylinder"},
                       {"center", {500, y}},
                       {"radius", 20},
                       {"hard_radius", 20},
                       {"danger_radius", 25}});
  }
  const nlohmann::json doc = {
      {"bounds", {{"x", {0, 1000}}, {"y", {0, 1000}}, {"z", {0, 200}}}},
      {"start", {50, 500, 100}},
      {"target", {950, 500, 100}},
      {"altitude", {{"min", 0}, {"max", 200}}},
      {"threats", threats},
  };
  auto scenario = std::make_shared<const Scenario>(parse_scenario(doc, "."));
  return Problem{std::make_shared<const Objective>(scenario), SplineSpec{control_points, 3}};
}

}  // namespace

TEST_CASE("smoothing fallback: more control points only when no smoothed path was feasible") {
  const Problem problem = narrow_gap_problem(4);
  const SeederRegistry registry = builtin_seeder_registry();
  const auto mspgpp = registry.create("mspgpp", registry.default_options("mspgpp"));
  int smoothed = 0, fell_back = 0;
  for (std::uint64_t seed : {1, 2, 5, 6}) {
    CAPTURE(seed);
    const SeedResult r = mspgpp->seed(problem, SeedRequest{seed, Budget{10, 0, 0}, 5});
    REQUIRE(r.found());
    const std::size_t first = r.candidates.front().control_points.size();
    // Either every candidate is a smoothed one (4 points), or none is: the cascade runs for the
    // whole seeding or not at all, and then offers 8, 16 or the raw path's many more.
    for (const Candidate& c : r.candidates) {
      CHECK(c.evaluation.feasible);
      CHECK((c.control_points.size() == 4) == (first == 4));
      if (first != 4) CHECK(c.control_points.size() >= 8);
    }
    (first == 4 ? smoothed : fell_back) += 1;
  }
  // Both happen among these seeds (as measured: seeds 1 and 2 smooth, 5 and 6 fall back to 8).
  CHECK(smoothed >= 1);
  CHECK(fell_back >= 1);
}

TEST_CASE("smoothing fallback: not needed where the candidates' splines fit") {
  // The seeds that fell back with 4 control points: with 12 their grown paths have feasible fits.
  const Problem problem = narrow_gap_problem(12);
  const SeederRegistry registry = builtin_seeder_registry();
  const auto mspgpp = registry.create("mspgpp", registry.default_options("mspgpp"));
  for (std::uint64_t seed : {5, 6}) {
    CAPTURE(seed);
    const SeedResult r = mspgpp->seed(problem, SeedRequest{seed, Budget{10, 0, 0}, 5});
    REQUIRE(r.found());
    for (const Candidate& c : r.candidates) CHECK(c.control_points.size() == 12);
  }
}
