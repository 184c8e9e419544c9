// One plant-growth run (paper §III-A steps 1-6, §III-B threat sphere, §III-C avoidance cone).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <numeric>

#include "binomial_bound.hpp"
#include "plant_growth/avoidance_cone.hpp"
#include "plant_growth/growth.hpp"
#include "plant_growth/light_field.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/objective/feasibility.hpp"
#include "sprout/path/obstacle_model.hpp"

using namespace sprout;
using namespace sprout::plant_growth;
using sprout::test::small_scenario;

namespace {

constexpr int kSeeds = 20;

// Seeds to run: kSeeds, or SPROUT_MEASURE_SEEDS when set, to measure a rate by hand.
int growth_seed_count() {
  const char* n = std::getenv("SPROUT_MEASURE_SEEDS");
  return n ? std::max(1, std::atoi(n)) : kSeeds;
}

// The paper's growth: always toward the brightest cube.
GrowthParams pgpp() {
  GrowthParams p;
  p.choice_pool = 1;
  return p;
}

GrowthParams mspgpp() {
  GrowthParams p = pgpp();
  p.threat_sphere = true;
  p.avoidance_cone = true;
  return p;
}

bool collides_with_threat(const Scenario& s, const Waypoints& path) {
  for (const auto& v : assess_safety(s, path, false).violations) {
    if (v.kind == ViolationKind::threat_collision) return true;
  }
  return false;
}

// Runs seeds 1..n; checks every path found ends where it must; returns how many reached.
int reached_count(const Scenario& s, const GrowthParams& p, bool check_hard_radius, int n) {
  int reached = 0;
  double ms = 0;
  for (int seed = 1; seed <= n; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    const auto t0 = std::chrono::steady_clock::now();
    const GrowthOutcome out = grow(s, p, rng);
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    CHECK(out.cycles <= p.max_cycles);
    if (!out.path) continue;
    ++reached;
    const Waypoints& path = *out.path;
    REQUIRE(path.size() >= 2);
    CHECK(path.front() == s.start);
    CHECK(path.back() == s.target);
    for (std::size_t i = 1; i < path.size(); ++i) CHECK(path[i] != path[i - 1]);
    if (check_hard_radius) CHECK_FALSE(collides_with_threat(s, path));
  }
  MESSAGE("mean time per run " << ms / n << " ms (not asserted)");
  return reached;
}

// The target at the centre of a closed ring of cylinders (neighbours overlap, no top or bottom
// to fly over or under): no growth can get in.
Scenario walled_in_target() {
  nlohmann::json threats = nlohmann::json::array();
  constexpr int kPillars = 16;
  for (int i = 0; i < kPillars; ++i) {
    const double a = 2 * std::numbers::pi * i / kPillars;
    threats.push_back({{"shape", "cylinder"},
                       {"center", {20 + 50 * std::cos(a), 3 + 50 * std::sin(a)}},
                       {"radius", 15},
                       {"hard_radius", 15},
                       {"danger_radius", 20}});
  }
  const nlohmann::json doc = {
      {"bounds", {{"x", {-100, 100}}, {"y", {-100, 100}}, {"z", {0, 100}}}},
      {"start", {-80, 3, 50}},
      {"target", {20, 3, 50}},
      {"altitude", {{"min", 0}, {"max", 100}}},
      {"threats", threats},
  };
  return parse_scenario(doc, ".");
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

}  // namespace

TEST_CASE("growth: PGPP and MSPGPP reach the target on the paper scenario") {
  // Model: each seed's run reaches the target independently at a rate p. Measured by hand
  // (SPROUT_MEASURE_SEEDS=1000 build/bin/sprout_tests -tc="growth: PGPP*"): 1000 of 1000 for
  // both, so p is taken as 0.997, the rule-of-three lower 95 % bound (1 - 3/1000). The floor is
  // the count that kSeeds runs at that rate fall below with probability <= 1e-3: 18 of 20.
  constexpr double kPgppRate = 0.997, kMspgppRate = 0.997;
  const int n = growth_seed_count();
  const auto s = sprout::test::paper();
  const int pgpp_reached = reached_count(*s, pgpp(), false, n);
  const int mspgpp_reached = reached_count(*s, mspgpp(), true, n);
  MESSAGE("PGPP reached the target in " << pgpp_reached << "/" << n << " runs, MSPGPP in "
                                        << mspgpp_reached << "/" << n);
  if (n != kSeeds) return;  // a measurement: the counts above are its result
  // P(X <= 17) ~ C(20,3) 0.003^3 = 3.1e-5 <= 1e-3 < P(X <= 18) = 1 - 0.997^20 - 20 (0.003)
  // 0.997^19 = 1.6e-3.
  REQUIRE(test::binomial_floor(kSeeds, kPgppRate, 1e-3) == 18);
  CHECK(pgpp_reached >= test::binomial_floor(kSeeds, kPgppRate, 1e-3));
  CHECK(mspgpp_reached >= test::binomial_floor(kSeeds, kMspgppRate, 1e-3));
}

TEST_CASE("growth: the same seed grows the same path") {
  const auto s = sprout::test::paper();
  for (const GrowthParams& p : {pgpp(), mspgpp()}) {
    Rng a(7), b(7);
    const GrowthOutcome first = grow(*s, p, a);
    const GrowthOutcome second = grow(*s, p, b);
    REQUIRE(first.path.has_value() == second.path.has_value());
    if (first.path) CHECK(*first.path == *second.path);
    CHECK(first.cycles == second.cycles);
    CHECK(first.nodes == second.nodes);
    CHECK(first.light_evaluations == second.light_evaluations);
  }
}

TEST_CASE("growth: a bud within one step of the target grows exactly onto it") {
  const Scenario s = small_scenario();  // start (-20, 3, 50), target (20, 3, 50), no threats
  GrowthParams p = pgpp();
  p.step = 45;
  Rng rng(1);
  const GrowthOutcome out = grow(s, p, rng);
  REQUIRE(out.path);
  CHECK(out.cycles == 1);
  CHECK(out.nodes == 1);
  REQUIRE(out.path->size() == 2);
  CHECK(out.path->front() == s.start);
  CHECK(out.path->back() == s.target);
}

TEST_CASE("growth: a walled-in target fails in bounded time") {
  const Scenario s = walled_in_target();
  for (const GrowthParams& p : {pgpp(), mspgpp()}) {
    Rng rng(3);
    const GrowthOutcome out = grow(s, p, rng);
    CHECK_FALSE(out.path.has_value());
    CHECK(out.cycles <= p.max_cycles);
    MESSAGE("walled in: gave up after " << out.cycles << " cycles, " << out.nodes << " nodes");
  }
}

TEST_CASE("growth: the light field dims shadowed cubes and darkens cubes inside threats") {
  // One sphere of radius 9 at (0, 3, 50), on the line from start to target: the eight cubes
  // around its centre lie inside it.
  const Scenario s = small_scenario(nlohmann::json::array(
      {{{"center", {0, 3, 50}}, {"radius", 9}, {"hard_radius", 9}, {"danger_radius", 20}}}));
  const ObstacleModel model(s, false);
  const CubeLattice lattice(50, 10);
  LightField field(model, lattice, 0.5);
  const Vec3 bud(-20, 3, 50);
  field.illuminate(bud);
  REQUIRE(field.size() > 0);
  REQUIRE(field.lit_count() > 0);
  // illuminate() lights only as many cubes as the brightest need; complete() lights them all,
  // and the brightest it found must be the complete field's.
  std::vector<std::size_t> lazy;
  for (std::size_t r = 0; r < field.lit_count(); ++r) lazy.push_back(field.brightest(r));
  CHECK(field.evaluations() < field.size());
  field.complete();
  std::vector<std::size_t> by_light(field.size());
  std::iota(by_light.begin(), by_light.end(), std::size_t{0});
  std::stable_sort(by_light.begin(), by_light.end(),
                   [&](std::size_t a, std::size_t b) { return field.light(a) > field.light(b); });
  by_light.resize(lazy.size());
  CHECK(lazy == by_light);
  double lit_sum = 0;
  int dark = 0, shadowed = 0;
  for (std::size_t c = 0; c < field.size(); ++c) {
    const Vec3 x = field.centre(c);
    CHECK((x - bud).norm() <= 50 + 1e-9);  // eq. 13: only the ball of radius d
    double expected = (s.target - bud).squaredNorm() / (s.target - x).squaredNorm();  // eq. 14
    if ((x - s.zones[0].center).norm() <= 9) {
      expected = 0;
      ++dark;
    } else if (model.occludes(0, x, s.target)) {
      expected *= 0.5;
      ++shadowed;
    }
    CHECK(field.light(c) == doctest::Approx(expected));
    lit_sum += field.light(c);
  }
  CHECK(field.total() == doctest::Approx(lit_sum));
  CHECK(dark == 8);
  CHECK(shadowed > 0);
  for (std::size_t r = 1; r < field.lit_count(); ++r) {
    CHECK(field.light(field.brightest(r - 1)) >= field.light(field.brightest(r)));
  }
  // The brightest cube is not behind the sphere: its line of sight to the target is free.
  CHECK_FALSE(model.occludes(0, field.centre(field.brightest(0)), s.target));
}

TEST_CASE("growth: the avoidance cone turns a direction aimed at a threat out to alpha_0") {
  // One sphere with R_o = 5 and R_hard = 10 at (0, 3, 50); the bud 30 m away on the x axis.
  const Scenario s = small_scenario(nlohmann::json::array(
      {{{"center", {0, 3, 50}}, {"radius", 5}, {"hard_radius", 10}, {"danger_radius", 40}}}));
  const ObstacleModel model(s, true);
  const Vec3 bud(-30, 3, 50);
  const auto cone = nearest_cone(model, bud);
  REQUIRE(cone);
  CHECK(cone->half_angle == doctest::Approx(std::asin(10.0 / 30.0)));  // eq. 20 with R_hard
  Rng rng(5);

  SUBCASE("straight at the centre: turned toward the target's side") {
    const Vec3 toward(30, 0, 10);  // the target lies above the axis
    const Vec3 turned = steer_out_of_cone(*cone, Vec3(1, 0, 0), toward, rng);
    CHECK(turned.norm() == doctest::Approx(1.0));
    CHECK(angle_between(turned, cone->axis) >= cone->half_angle);
    CHECK(angle_between(turned, cone->axis) == doctest::Approx(cone->half_angle + kConeMarginRad));
    CHECK(turned.z() > 0);
  }
  SUBCASE("straight at the centre with the target behind it: still turned out") {
    const Vec3 turned = steer_out_of_cone(*cone, Vec3(1, 0, 0), Vec3(60, 0, 0), rng);
    CHECK(angle_between(turned, cone->axis) >= cone->half_angle);
  }
  SUBCASE("inside the cone: turned within its plane, on its own side") {
    const Vec3 d = Vec3(1, -0.1, 0).normalized();
    const Vec3 turned = steer_out_of_cone(*cone, d, Vec3(30, 0, 0), rng);
    CHECK(angle_between(turned, cone->axis) >= cone->half_angle);
    CHECK(turned.y() < 0);
    CHECK(std::fabs(turned.z()) < 1e-12);
  }
  SUBCASE("outside the cone: unchanged") {
    const Vec3 d = Vec3(1, 1, 0).normalized();
    CHECK(steer_out_of_cone(*cone, d, Vec3(30, 0, 0), rng) == d);
  }
  SUBCASE("beyond L_safe there is no cone (eq. 19)") {
    CHECK_FALSE(nearest_cone(model, Vec3(-45, 3, 50)));
  }
}

TEST_CASE("growth: a cylinder's avoidance cone is horizontal") {
  const Scenario s = small_scenario(nlohmann::json::array({{{"shape", "cylinder"},
                                                            {"center", {0, 3}},
                                                            {"radius", 5},
                                                            {"hard_radius", 10},
                                                            {"danger_radius", 40}}}));
  const ObstacleModel model(s, true);
  const auto cone = nearest_cone(model, Vec3(-30, 3, 50));
  REQUIRE(cone);
  CHECK(cone->horizontal);
  Rng rng(5);
  const Vec3 d = Vec3(1, 0, 0.5).normalized();  // aimed at the axis, climbing
  const Vec3 turned = steer_out_of_cone(*cone, d, Vec3(30, 5, 0), rng);
  const Vec3 horizontal(turned.x(), turned.y(), 0);
  CHECK(angle_between(horizontal, cone->axis) >= cone->half_angle);
  CHECK(turned.y() > 0);                        // toward the target's side
  CHECK(turned.z() == doctest::Approx(d.z()));  // the climb is kept
  CHECK(turned.norm() == doctest::Approx(1.0));
}
