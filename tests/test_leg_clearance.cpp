// How high a mission's straight legs fly above the ground (sampled densely), and --min-clearance
// in the thinning's acceptance rule: dropped waypoints come back until every leg keeps it, and a
// leg still below it is one of the path's own.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "scenario_fixtures.hpp"
#include "sprout/mission/leg_clearance.hpp"
#include "sprout/mission/path_thinning.hpp"

using namespace sprout;

namespace {

// The paper's box and hills without threats, so that only the terrain matters.
Scenario hilly_scenario() {
  nlohmann::json doc = {{"bounds", {{"x", {0, 1045}}, {"y", {0, 879}}, {"z", {0, 400}}}},
                        {"start", {100, 100, 300}},
                        {"target", {850, 750, 250}},
                        {"altitude", {{"min", 0}, {"max", 400}}},
                        {"threats", nlohmann::json::array()},
                        {"terrain",
                         {{"type", "synthetic"},
                          {"seed", 17},
                          {"cell_size", 5},
                          {"hills", 14},
                          {"max_height", 250}}}};
  return parse_scenario(doc, ".");
}

// From (100, 100) to (850, 750) every metre or so, `above` metres over the hills: thinned with a
// wide tolerance, its straight legs cut through the hills' tops.
Waypoints terrain_following(const Scenario& s, double above) {
  Waypoints path;
  const std::size_t n = 1000;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    const double x = 100 + 750 * t, y = 100 + 650 * t;
    path.push_back(Vec3(x, y, s.ground(x, y) + above));
  }
  return path;
}

double lowest(const std::vector<LegClearance>& legs) {
  return legs[lowest_leg(legs)].metres;
}

}  // namespace

TEST_CASE("leg clearance: without terrain it is the height above z = 0, sampled along the leg") {
  const Scenario s = test::small_scenario();
  CHECK(leg_clearance_step(s) == 1.0);
  const auto legs = leg_clearances(s, {{-20, 3, 50}, {0, 3, 10}, {20, 3, 60}});
  REQUIRE(legs.size() == 2);
  CHECK(legs[0].metres == doctest::Approx(10));
  CHECK(legs[0].where.x() == doctest::Approx(0));
  CHECK(legs[1].metres == doctest::Approx(10));
  CHECK(lowest_leg(legs) == 0);  // the first of two equal ones
}

TEST_CASE("leg clearance: over terrain the samples are at most a metre and a cell apart") {
  const Scenario s = hilly_scenario();
  REQUIRE(s.terrain);
  CHECK(leg_clearance_step(s) == 1.0);  // cells of 5 m
  // One long leg: its lowest sample is no higher than any point on a finer grid allows, to within
  // what the terrain can rise in half a metre (its slopes stay below 2 here).
  const Waypoints leg = {{100, 100, 260}, {850, 750, 260}};
  const auto legs = leg_clearances(s, leg);
  REQUIRE(legs.size() == 1);
  double finest = INFINITY;
  for (int k = 0; k <= 100000; ++k) {
    const Vec3 p = leg[0] + (leg[1] - leg[0]) * (k / 100000.0);
    finest = std::min(finest, p.z() - s.ground(p.x(), p.y()));
  }
  CHECK(legs[0].metres >= finest - 0.01);
  CHECK(legs[0].metres <= finest + 1.0);
  CHECK(legs[0].where.z() - s.ground(legs[0].where.x(), legs[0].where.y()) ==
        doctest::Approx(legs[0].metres));
}

TEST_CASE("thinning with a minimum clearance puts waypoints back until every leg keeps it") {
  const Scenario s = hilly_scenario();
  const Waypoints path = terrain_following(s, 20);
  const double dense = lowest(leg_clearances(s, path));
  REQUIRE(dense > 19);  // the dense path's own legs keep nearly 20 m

  const ThinnedPath plain = thin_path(s, path, 50);
  REQUIRE(lowest(plain.legs) < 15);  // without the rule, a wide tolerance cuts the hills
  CHECK(plain.restored_for_clearance == 0);

  const ThinnedPath kept = thin_path(s, path, 50, 15.0);
  CHECK(lowest(kept.legs) >= 15);
  CHECK(kept.restored_for_clearance > 0);
  CHECK(kept.points.size() > plain.points.size());
  CHECK(kept.points.size() < path.size() / 4);  // still a thinned mission
  CHECK(kept.safety.feasible);
  for (std::size_t i = 0; i < kept.kept.size(); ++i) CHECK(kept.points[i] == path[kept.kept[i]]);

  // A clearance the path itself does not keep: every leg below it is one of the path's own legs,
  // with nothing left to put back.
  const ThinnedPath impossible = thin_path(s, path, 50, 25.0);
  const std::size_t worst = lowest_leg(impossible.legs);
  CHECK(impossible.legs[worst].metres < 25);
  for (std::size_t leg = 0; leg < impossible.legs.size(); ++leg) {
    if (impossible.legs[leg].metres < 25)
      CHECK(impossible.kept[leg + 1] == impossible.kept[leg] + 1);
  }
}

TEST_CASE("thinning without a minimum clearance is the thinning of before") {
  const Scenario s = hilly_scenario();
  const Waypoints path = terrain_following(s, 20);
  const ThinnedPath a = thin_path(s, path, 50);
  const ThinnedPath b = thin_path(s, path, 50, std::nullopt);
  CHECK(a.kept == b.kept);
  // A clearance every leg already keeps changes nothing either.
  const ThinnedPath c = thin_path(s, path, 50, lowest(a.legs));
  CHECK(c.kept == a.kept);
  CHECK(c.restored_for_clearance == 0);
}
