// Routes (route.hpp, docs/routes.md): how a path passes each threat, on hand-made paths.
#include <doctest/doctest.h>

#include "path_fixtures.hpp"
#include "scenario_fixtures.hpp"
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
