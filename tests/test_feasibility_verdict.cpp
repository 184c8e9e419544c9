// ObstacleModel::path_clear at R_hard (Objective::total's verdict) gives assess_safety's verdict:
// on random paths over the paper's hills through random spheres and cylinders, feasible and not,
// every verdict is the same.
#include <doctest/doctest.h>

#include <cstddef>

#include "random_threats.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/feasibility.hpp"
#include "sprout/path/obstacle_model.hpp"

using namespace sprout;

TEST_CASE("feasibility verdict: path_clear at R_hard is assess_safety's verdict, path by path") {
  std::size_t feasible = 0, infeasible = 0;
  for (const std::size_t count : {std::size_t{0}, std::size_t{4}, std::size_t{40}}) {
    CAPTURE(count);
    Scenario s = parse_scenario(builtin_scenario_document("paper"), ".");
    Rng rng(900 + count);
    s.threats = test::random_threats(count, 1045, rng);
    build_derived(s);
    const ObstacleModel solids(s, /*threat_sphere=*/true);
    for (int trial = 0; trial < 400; ++trial) {
      CAPTURE(trial);
      // From the start to the target through a few random points: some below the hills' tops,
      // some beyond the box or the altitude band, some through threats, some clear of all.
      Waypoints path{s.start};
      const std::size_t bends = rng.index(6);
      for (std::size_t i = 0; i < bends; ++i) {
        path.push_back({rng.uniform(-20, 1065), rng.uniform(-20, 899), rng.uniform(60, 420)});
      }
      path.push_back(s.target);
      const bool verdict = solids.path_clear(path);
      CHECK(verdict == assess_safety(s, path, false).feasible);
      (verdict ? feasible : infeasible) += 1;
    }
  }
  // Both verdicts were exercised.
  CHECK(feasible > 20);
  CHECK(infeasible > 20);
}
