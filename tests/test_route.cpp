// Routes (route.hpp, docs/routes.md): how a path passes each threat, on hand-made paths.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "path_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"

using namespace sprout;

namespace {

// Start (-20, 3, 50) to target (20, 3, 50), bending through `via`.
Waypoints through(const Vec3& via) {
  return resample_by_arc_length({{-20, 3, 50}, via, {20, 3, 50}}, 100);
}

nlohmann::json sphere_at(double x, double y, double z) {
  return {{"center", {x, y, z}}, {"radius", 1}, {"hard_radius", 1}, {"danger_radius", 10}};
}

}  // namespace

TEST_CASE("route: left or right of a sphere, seen flying from start to target") {
  const Scenario s = test::small_scenario(nlohmann::json::array({sphere_at(0, 0, 50)}));
  // Flying +x, the sphere at y = 0 lies on the right of a path north of it: it passes left.
  CHECK(route_of(s, through({0, 10, 50})) == "L");
  CHECK(route_of(s, through({0, -10, 50})) == "R");
  // The straight line at y = 3 passes 3 m north of the centre, outside the 1 m hard radius.
  CHECK(route_of(s, through({0, 3, 50})) == "L");
}

TEST_CASE("route: the side is the same for every path of one homotopy class") {
  const Scenario s = test::small_scenario(nlohmann::json::array({sphere_at(0, 0, 50)}));
  // Wild but homotopic deformations of the northern pass: all 'L'.
  CHECK(route_of(s, through({-15, 40, 50})) == "L");
  CHECK(route_of(s, through({15, 2, 30})) == "L");
  CHECK(route_of(s, resample_by_arc_length({{-20, 3, 50}, {-30, 30, 50}, {30, 30, 50}, {20, 3, 50}},
                                           100)) == "L");
  // A path that crosses to the south before the sphere and back after it passes right.
  CHECK(route_of(s, resample_by_arc_length({{-20, 3, 50}, {-5, -30, 50}, {5, -30, 50}, {20, 3, 50}},
                                           100)) == "R");
}

TEST_CASE("route: over or under a sphere whose footprint the track crosses") {
  const Scenario s = test::small_scenario(nlohmann::json::array({sphere_at(0, 3, 50)}));
  CHECK(route_of(s, through({0, 3, 80})) == "O");
  CHECK(route_of(s, through({0, 3, 20})) == "U");
  CHECK(route_of(s, through({0, 10, 80})) == "L");  // beside it, however high
}

TEST_CASE("route: a cylinder is passed beside, over its top or under its bottom") {
  nlohmann::json cylinder = {{"shape", "cylinder"}, {"center", {0, 3}},   {"radius", 2},
                             {"hard_radius", 2},    {"danger_radius", 5}, {"z_max", 40}};
  const Scenario s = test::small_scenario(nlohmann::json::array({cylinder}));
  CHECK(route_of(s, through({0, 3, 60})) == "O");
  CHECK(route_of(s, through({0, -20, 30})) == "R");
  cylinder.erase("z_max");
  cylinder["z_min"] = 60;
  const Scenario above = test::small_scenario(nlohmann::json::array({cylinder}));
  CHECK(route_of(above, through({0, 3, 30})) == "U");
  CHECK(route_of(above, through({0, 3, 70})) == "X");  // through it: only an infeasible path
}

TEST_CASE("route: a far threat has the straight line's symbol; one on the line's extension none") {
  const Scenario s = test::small_scenario(
      nlohmann::json::array({sphere_at(0, 0, 50), sphere_at(0, 90, 50), sphere_at(60, 3, 50)}));
  // The threat at y = 90 lies north of both paths, the one at x = 60 beyond the target.
  CHECK(route_of(s, through({0, 10, 50})) == "LR-");
  CHECK(route_of(s, through({0, -10, 50})) == "RR-");
  // A path that swings north of the far threat too passes it on the other side.
  CHECK(route_of(s, resample_by_arc_length({{-20, 3, 50}, {-10, 95, 50}, {10, 95, 50}, {20, 3, 50}},
                                           100))[1] == 'L');
}

TEST_CASE("route: the paper's corridors are different routes") {
  const Scenario s = *test::paper();
  const std::string north = route_of(s, test::paper_route(s));
  CHECK(north == "LLLL");
  Waypoints south = {s.start,         {300, 120, 280}, {520, 180, 270},
                     {700, 300, 260}, {820, 520, 255}, s.target};
  CHECK(route_of(s, BSplineBasis(south.size(), 3, 100).evaluate(south)) == "RRRR");
  // Between the first and second threat of Table 1, (400, 450) and (480, 370).
  Waypoints between = {s.start, {250, 330, 200}, {440, 410, 280}, {640, 560, 260}, s.target};
  CHECK(route_of(s, BSplineBasis(between.size(), 3, 100).evaluate(between))[0] == 'R');
  CHECK(route_of(s, BSplineBasis(between.size(), 3, 100).evaluate(between))[1] == 'L');
}

namespace {

// The route's side by its definition, the sum of the angles each segment sweeps around the
// threat's axis (docs/routes.md), as a plain loop: what route_of's crossing count must agree with.
char side_by_angle_sum(const Waypoints& path, const Vec3& centre) {
  double winding = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const Vec2 a = (path[j] - centre).head<2>(), b = (path[j + 1] - centre).head<2>();
    winding += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  if (std::fabs(winding) < 1e-6) return '-';
  return winding > 0 ? 'R' : 'L';
}

}  // namespace

TEST_CASE("route: the side counted by crossings is the side of the summed angles") {
  // Random tracks that loop, zigzag and double back over the small scenario's box, and threats of
  // a tiny footprint anywhere on it: on the start-target line and its extensions, near the
  // tracks, inside their loops.
  Rng rng(41);
  for (int trial = 0; trial < 300; ++trial) {
    CAPTURE(trial);
    Waypoints path{{-20, 3, 50}};
    const std::size_t bends = 2 + rng.index(12);
    for (std::size_t i = 0; i < bends; ++i) {
      path.push_back({rng.uniform(-90, 90), rng.uniform(-90, 90), 50});
    }
    path.push_back({20, 3, 50});
    nlohmann::json threats = nlohmann::json::array();
    std::vector<Vec3> centres;
    for (int k = 0; k < 20; ++k) {
      Vec3 c(rng.uniform(-95, 95), rng.uniform(-95, 95), 50);
      if (k % 5 == 0) c.y() = 3;  // on the start-target line or its extensions
      // Not on the start or the target, which the scenario refuses.
      if ((c - path.front()).norm() < 1 || (c - path.back()).norm() < 1) c.x() += 3;
      centres.push_back(c);
      threats.push_back({{"center", {c.x(), c.y(), c.z()}},
                         {"radius", 0.01},
                         {"hard_radius", 0.01},
                         {"danger_radius", 0.02}});
    }
    const Scenario s = test::small_scenario(threats);
    const std::string route = route_of(s, path);
    REQUIRE(route.size() == centres.size());
    for (std::size_t k = 0; k < centres.size(); ++k) {
      CAPTURE(k);
      const char symbol = route[k];
      if (symbol == 'O' || symbol == 'U') continue;  // the track crosses its footprint
      CHECK(symbol == side_by_angle_sum(path, centres[k]));
    }
  }
}
