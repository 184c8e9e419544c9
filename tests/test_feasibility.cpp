// Every infinite branch of Z (cost-model §5), and the safety figures.
#include <doctest/doctest.h>

#include <cmath>

#include "scenario_fixtures.hpp"
#include "sprout/objective/objective.hpp"

using namespace sprout;
using sprout::test::one_sphere;
using sprout::test::small_scenario;

namespace {

bool has_reason(const Evaluation& e, ViolationKind kind) {
  for (const auto& v : e.safety.violations) {
    if (v.kind == kind) return true;
  }
  return false;
}

Evaluation evaluate(const Scenario& s, const Waypoints& path) {
  return Objective(std::make_shared<const Scenario>(s)).evaluate(path);
}

}  // namespace

TEST_CASE("feasibility: a clear path is feasible and reports its clearances") {
  const Scenario s = small_scenario(one_sphere());
  const Waypoints path = {{-20, 3, 50}, {0, 3, 50}, {20, 3, 50}};
  const Evaluation e = evaluate(s, path);
  CHECK(e.feasible);
  CHECK(e.safety.violations.empty());
  CHECK(std::isfinite(e.total));
  CHECK(e.safety.min_threat_clearance == doctest::Approx(3.0 - 1.0));  // node (0,3,50), R_hard 1
  CHECK(std::isnan(e.safety.min_terrain_clearance));                   // no terrain
  CHECK(e.safety.within_maneuver_limits);
}

TEST_CASE("feasibility: a waypoint outside the box") {
  const Scenario s = small_scenario();
  const Evaluation e = evaluate(s, {{-20, 3, 50}, {0, 150, 50}, {20, 3, 50}});
  CHECK_FALSE(e.feasible);
  CHECK(std::isinf(e.total));
  CHECK(has_reason(e, ViolationKind::outside_bounds));
}

TEST_CASE("feasibility: a waypoint outside the altitude band (eq. 4)") {
  Scenario s = small_scenario();
  s.altitude.min = 40;
  s.altitude.max = 60;
  const Evaluation e = evaluate(s, {{-20, 3, 50}, {0, 3, 65}, {20, 3, 50}});
  CHECK_FALSE(e.feasible);
  REQUIRE(has_reason(e, ViolationKind::altitude_band));
  CHECK(e.safety.violations[0].worst == doctest::Approx(5.0));
  CHECK(e.safety.violations[0].segment_or_waypoint == 1);
}

TEST_CASE("feasibility: a check node within a threat's hard radius (eq. 7)") {
  // Both waypoints are clear; only the check nodes between them cross the sphere.
  Scenario s = small_scenario(nlohmann::json::array(
      {{{"center", {0, 0, 50}}, {"radius", 4}, {"hard_radius", 5}, {"danger_radius", 10}}}));
  const Evaluation e = evaluate(s, {{-20, 3, 50}, {20, 3, 50}});
  CHECK_FALSE(e.feasible);
  REQUIRE(has_reason(e, ViolationKind::threat_collision));
  const Violation& v = e.safety.violations[0];
  CHECK(v.threat == std::optional<std::size_t>(0));
  // |x| <= 4 puts sqrt(x^2 + 9) <= 5: nodes x = -4..4.
  CHECK(v.count == 9);
  CHECK(v.worst == doctest::Approx(2.0));
  CHECK(e.safety.min_threat_clearance == doctest::Approx(-2.0));
}

TEST_CASE("feasibility: a check node below terrain plus the safe radius") {
  nlohmann::json doc = {
      {"bounds", {{"x", {0, 200}}, {"y", {0, 200}}, {"z", {0, 400}}}},
      {"start", {10, 10, 390}},
      {"target", {190, 190, 390}},
      {"altitude", {{"min", 0}, {"max", 400}}},
      {"threats", nlohmann::json::array()},
      {"terrain", {{"type", "synthetic"}, {"seed", 3}, {"cell_size", 5}, {"max_height", 300}}}};
  const Scenario s = parse_scenario(doc, ".");
  // Find the highest terrain node and dive to 1 m above it.
  Vec3 peak(0, 0, -1);
  for (std::size_t r = 0; r < s.terrain->rows(); ++r) {
    for (std::size_t c = 0; c < s.terrain->cols(); ++c) {
      if (s.terrain->at(r, c) > peak.z()) peak = Vec3(c * 5.0, r * 5.0, s.terrain->at(r, c));
    }
  }
  const Waypoints path = {s.start, Vec3(peak.x(), peak.y(), peak.z() + 1.0), s.target};
  const Evaluation e = evaluate(s, path);
  CHECK_FALSE(e.feasible);
  CHECK(has_reason(e, ViolationKind::terrain_collision));
  CHECK(e.safety.min_terrain_clearance <= 1.0 + 1e-9);

  const Waypoints high = {s.start, Vec3(peak.x(), peak.y(), 395), s.target};
  const Evaluation ok = evaluate(s, high);
  CHECK(ok.feasible);
  CHECK(ok.safety.min_terrain_clearance > 10.0);
}

TEST_CASE("feasibility: zero weights never hide an infeasible path") {
  auto s = std::make_shared<Scenario>(small_scenario(nlohmann::json::array(
      {{{"center", {0, 0, 50}}, {"radius", 4}, {"hard_radius", 5}, {"danger_radius", 10}}})));
  s->weights = {0, 0, 0, 0};
  const Objective objective(s);
  const Waypoints path = {{-20, 3, 50}, {20, 3, 50}};
  CHECK(std::isinf(objective.evaluate(path).total));
  CHECK(std::isinf(objective.total(path)));
}

TEST_CASE("feasibility: maneuver limits are a flag, not an infinity") {
  const Scenario s = small_scenario();
  // A 90 degree turn beyond the 45 degree yaw limit.
  const Evaluation e = evaluate(s, {{-20, 3, 50}, {0, 3, 50}, {0, 20, 50}, {20, 3, 50}});
  CHECK(e.feasible);
  CHECK_FALSE(e.safety.within_maneuver_limits);
  CHECK(e.safety.max_yaw_deg > 45.0);
}

TEST_CASE("feasibility: terrain-referenced altitude reads z above the ground") {
  nlohmann::json doc = {{"bounds", {{"x", {0, 200}}, {"y", {0, 200}}, {"z", {0, 400}}}},
                        {"start", {10, 10, 300}},
                        {"target", {190, 190, 300}},
                        {"altitude", {{"min", 20}, {"max", 400}, {"reference", "terrain"}}},
                        {"threats", nlohmann::json::array()},
                        {"threats", nlohmann::json::array()},
                        {"terrain", {{"type", "synthetic"}, {"seed", 5}, {"max_height", 150}}}};
  const Scenario s = parse_scenario(doc, ".");
  const Vec3 mid(100, 100, s.terrain->height(100, 100) + 15);  // 15 m above ground: too low
  const Evaluation e = evaluate(s, {s.start, mid, s.target});
  CHECK(has_reason(e, ViolationKind::altitude_band));
  const Vec3 ok(100, 100, s.terrain->height(100, 100) + 25);
  CHECK_FALSE(has_reason(evaluate(s, {s.start, ok, s.target}), ViolationKind::altitude_band));
}
