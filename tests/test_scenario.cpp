// Scenarios: the built-in paper scenario, defaults, the JSON round trip, valid threats and
// terrains and names. Refusals are in test_scenario_refusals.cpp.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "scenario_checks.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/scenario/scenario.hpp"
#include "sprout/scenario/terrain_sources.hpp"
#include "test_support.hpp"

namespace {

using nlohmann::json;
using sprout::InputError;
using sprout::Scenario;
using sprout::Vec3;
using sprout::test::check_catalogue;
using sprout::test::check_refused;
using sprout::test::contains;
using sprout::test::one_hill_terrain;
using sprout::test::parse_text;

// cost-model §2, written out independently of lib/sprout/scenario/threat.cpp.
struct ExpectedRadii {
  double hard, danger;
};
ExpectedRadii expected_radii(double r_o, double v_u, double r_u) {
  const double ratio = std::fabs(r_o - r_u) / (r_o + r_u);
  const double sphere = r_o + 2.0 * v_u * ratio;
  const double hard = std::max(sphere, r_o + r_u);
  const double danger = std::max(3.0 * (r_o + v_u * ratio), hard);
  return {hard, danger};
}

void check_vec(const Vec3& got, const Vec3& expected) {
  CHECK(got.x() == doctest::Approx(expected.x()));
  CHECK(got.y() == doctest::Approx(expected.y()));
  CHECK(got.z() == doctest::Approx(expected.z()));
}

// Every user-visible field of two scenarios (and what was derived from them) is the same.
void check_same(const Scenario& a, const Scenario& b) {
  CHECK(a.name == b.name);
  CHECK(a.bounds.min == b.bounds.min);
  CHECK(a.bounds.max == b.bounds.max);
  CHECK(a.start == b.start);
  CHECK(a.target == b.target);
  CHECK(a.uav.speed == b.uav.speed);
  CHECK(a.uav.safe_radius == b.uav.safe_radius);
  CHECK(a.uav.max_yaw_deg == b.uav.max_yaw_deg);
  CHECK(a.uav.max_pitch_deg == b.uav.max_pitch_deg);
  CHECK(a.altitude.min == b.altitude.min);
  CHECK(a.altitude.max == b.altitude.max);
  CHECK(a.altitude.cost_per_meter == b.altitude.cost_per_meter);
  CHECK(a.altitude.reference == b.altitude.reference);
  CHECK(a.maneuver.yaw_coeff == b.maneuver.yaw_coeff);
  CHECK(a.maneuver.pitch_coeff == b.maneuver.pitch_coeff);
  CHECK(a.weights.length == b.weights.length);
  CHECK(a.weights.altitude == b.weights.altitude);
  CHECK(a.weights.threat == b.weights.threat);
  CHECK(a.weights.maneuver == b.weights.maneuver);
  CHECK(a.evaluation.samples == b.evaluation.samples);
  CHECK(a.evaluation.threat_step == b.evaluation.threat_step);
  REQUIRE(a.threats.size() == b.threats.size());
  for (std::size_t i = 0; i < a.threats.size(); ++i) {
    CAPTURE(i);
    const auto &s = a.threats[i], &t = b.threats[i];
    CHECK(s.shape == t.shape);
    CHECK(s.center == t.center);
    CHECK(s.radius == t.radius);
    CHECK(s.z_min == t.z_min);
    CHECK(s.z_max == t.z_max);
    CHECK(s.hard_radius == t.hard_radius);
    CHECK(s.danger_radius == t.danger_radius);
  }
  REQUIRE(a.zones.size() == b.zones.size());
  for (std::size_t i = 0; i < a.zones.size(); ++i) {
    CAPTURE(i);
    CHECK(a.zones[i].radii.hard == b.zones[i].radii.hard);
    CHECK(a.zones[i].radii.danger == b.zones[i].radii.danger);
  }
  const auto &p = a.terrain_spec, &q = b.terrain_spec;
  CHECK(p.kind == q.kind);
  if (p.kind == sprout::TerrainKind::synthetic && q.kind == sprout::TerrainKind::synthetic) {
    CHECK(p.synthetic.seed == q.synthetic.seed);
    CHECK(p.synthetic.cell_size == q.synthetic.cell_size);
    CHECK(p.synthetic.hills == q.synthetic.hills);
    CHECK(p.synthetic.max_height == q.synthetic.max_height);
  }
  if (p.kind == sprout::TerrainKind::dem && q.kind == sprout::TerrainKind::dem) {
    CHECK(std::filesystem::path(p.dem.file).lexically_normal() ==
          std::filesystem::path(q.dem.file).lexically_normal());
    CHECK(p.dem.cell_size == q.dem.cell_size);
    CHECK(p.dem.origin_x == q.dem.origin_x);
    CHECK(p.dem.origin_y == q.dem.origin_y);
  }
  REQUIRE((a.terrain == nullptr) == (b.terrain == nullptr));
  if (a.terrain) {
    CHECK(a.terrain->rows() == b.terrain->rows());
    CHECK(a.terrain->cols() == b.terrain->cols());
    CHECK(a.terrain->cell_size() == b.terrain->cell_size());
    CHECK(a.terrain->max_height() == b.terrain->max_height());
    CHECK(a.ground(a.start.x(), a.start.y()) == b.ground(b.start.x(), b.start.y()));
    CHECK(a.ground(a.target.x(), a.target.y()) == b.ground(b.target.x(), b.target.y()));
  }
}

// The defaults of cost-model §1 for everything but threats and terrain.
void check_cost_model_defaults(const Scenario& s) {
  check_vec(s.bounds.min, Vec3(0, 0, 0));
  check_vec(s.bounds.max, Vec3(1045, 879, 400));
  check_vec(s.start, Vec3(100, 100, 300));
  check_vec(s.target, Vec3(850, 750, 250));
  CHECK(s.uav.speed == 20);
  CHECK(s.uav.safe_radius == 10);
  CHECK(s.uav.max_yaw_deg == 45);
  CHECK(s.uav.max_pitch_deg == 45);
  CHECK(s.altitude.min == 100);
  CHECK(s.altitude.max == 400);
  CHECK(s.altitude.cost_per_meter == 0.5);
  CHECK(s.altitude.reference == sprout::AltitudeReference::absolute);
  CHECK(s.maneuver.yaw_coeff == 0.6);
  CHECK(s.maneuver.pitch_coeff == 0.4);
  CHECK(s.weights.length == 1);
  CHECK(s.weights.altitude == 1);
  CHECK(s.weights.threat == 1);
  CHECK(s.weights.maneuver == 1);
  CHECK(s.evaluation.samples == 100);
  CHECK(s.evaluation.threat_step == 1.0);
}

}  // namespace

TEST_CASE("scenario: the built-in paper scenario is the cost-model defaults and Table 1") {
  const Scenario s = sprout::resolve_scenario("paper");
  CHECK(s.name == "paper");
  check_cost_model_defaults(s);

  struct Row {
    Vec3 center;
    double radius;
  };
  const std::vector<Row> table1 = {{Vec3(400, 450, 300), 20},
                                   {Vec3(480, 370, 300), 20},
                                   {Vec3(560, 290, 300), 30},
                                   {Vec3(300, 300, 300), 30}};
  REQUIRE(s.threats.size() == table1.size());
  REQUIRE(s.zones.size() == table1.size());
  for (std::size_t i = 0; i < table1.size(); ++i) {
    CAPTURE(i);
    CHECK(s.threats[i].shape == sprout::ThreatShape::sphere);
    check_vec(s.threats[i].center, table1[i].center);
    CHECK(s.threats[i].radius == table1[i].radius);
    CHECK_FALSE(s.threats[i].hard_radius.has_value());
    CHECK_FALSE(s.threats[i].danger_radius.has_value());
    const auto expected = expected_radii(table1[i].radius, 20, 10);
    CHECK(s.zones[i].radii.hard == doctest::Approx(expected.hard).epsilon(1e-12));
    CHECK(s.zones[i].radii.danger == doctest::Approx(expected.danger).epsilon(1e-12));
  }
  // The figures cost-model §2 prints for Table 1.
  CHECK(s.zones[0].radii.hard == doctest::Approx(100.0 / 3.0).epsilon(1e-12));
  CHECK(s.zones[0].radii.danger == doctest::Approx(80).epsilon(1e-12));
  CHECK(s.zones[1].radii.hard == doctest::Approx(100.0 / 3.0).epsilon(1e-12));
  CHECK(s.zones[1].radii.danger == doctest::Approx(80).epsilon(1e-12));
  CHECK(s.zones[2].radii.hard == doctest::Approx(50).epsilon(1e-12));
  CHECK(s.zones[2].radii.danger == doctest::Approx(120).epsilon(1e-12));
  CHECK(s.zones[3].radii.hard == doctest::Approx(50).epsilon(1e-12));
  CHECK(s.zones[3].radii.danger == doctest::Approx(120).epsilon(1e-12));

  // Generated hills below the start, so that the scenario is feasible (builtin_scenarios.cpp).
  REQUIRE(s.terrain != nullptr);
  CHECK(s.terrain_spec.kind == sprout::TerrainKind::synthetic);
  CHECK(s.terrain->max_height() <= s.terrain_spec.synthetic.max_height + 1e-3);
  CHECK(s.start.z() >= s.ground(s.start.x(), s.start.y()) + s.uav.safe_radius);
  CHECK(s.target.z() >= s.ground(s.target.x(), s.target.y()) + s.uav.safe_radius);
  CHECK(s.terrain->max_x() >= s.bounds.max.x());
  CHECK(s.terrain->max_y() >= s.bounds.max.y());
}

TEST_CASE("scenario: the paper document and the built-in agree") {
  const Scenario a = sprout::parse_scenario(sprout::builtin_scenario_document("paper"), ".");
  const Scenario b = sprout::resolve_scenario("paper");
  check_same(a, b);
  const auto names = sprout::builtin_scenario_names();
  CHECK(std::find(names.begin(), names.end(), "paper") != names.end());
}

TEST_CASE("scenario: an empty document takes every default") {
  const Scenario s = parse_text("{}");
  check_cost_model_defaults(s);
  CHECK(s.name == "unnamed");
  // cost-model §1: an absent "threats" is Table 1's four spheres; the paper's DEM is not
  // published, so an absent terrain is none.
  REQUIRE(s.threats.size() == 4);
  CHECK(s.threats[0].center == sprout::Vec3(400, 450, 300));
  CHECK(s.threats[0].radius == 20);
  CHECK(s.threats[3].center == sprout::Vec3(300, 300, 300));
  CHECK(s.threats[3].radius == 30);
  CHECK(s.zones.size() == 4);
  CHECK(parse_text(R"({"threats": []})").threats.empty());
  CHECK(s.terrain_spec.kind == sprout::TerrainKind::none);
  CHECK(s.terrain == nullptr);
  CHECK(s.ground(500, 500) == 0);
  CHECK(s.altitude_of(s.start) == s.start.z());
}

TEST_CASE("scenario: scenario_to_json round-trips") {
  sprout::test::TempDir dir;
  SUBCASE("the paper scenario") {
    const Scenario s = sprout::resolve_scenario("paper");
    const json j = sprout::scenario_to_json(s);
    const Scenario back = sprout::parse_scenario(j, dir.path());
    check_same(s, back);
    CHECK(sprout::scenario_to_json(back) == j);
  }
  SUBCASE("every field away from its default") {
    const Scenario s = parse_text(R"({
      "name": "everything",
      "bounds": {"x": [-100, 900], "y": [50, 800], "z": [10, 600]},
      "start": [0, 100, 320],
      "target": [800, 700, 280],
      "uav": {"speed": 15, "safe_radius": 5, "max_yaw_deg": 60, "max_pitch_deg": 30},
      "altitude": {"min": 120, "max": 500, "cost_per_meter": 0.25, "reference": "terrain"},
      "maneuver": {"yaw_coeff": 0.7, "pitch_coeff": 0.3},
      "weights": {"length": 2, "altitude": 0.5, "threat": 3, "maneuver": 0},
      "evaluation": {"samples": 57, "threat_step": 0.5},
      "threats": [
        {"center": [400, 450, 300], "radius": 20, "hard_radius": 40, "danger_radius": 90},
        {"shape": "cylinder", "center": [600, 300], "radius": 25, "z_min": 0, "z_max": 350},
        {"shape": "cylinder", "center": [200, 600], "radius": 15},
        {"center": [700, 200, 250], "radius": 12, "danger_radius": 70}
      ],
      "terrain": {"type": "synthetic", "seed": 99, "cell_size": 20, "hills": 3, "max_height": 60}
    })");
    const json j = sprout::scenario_to_json(s);
    const Scenario back = sprout::parse_scenario(j, dir.path());
    check_same(s, back);
    CHECK(sprout::scenario_to_json(back) == j);
    // The values really were read, not defaulted.
    CHECK(back.name == "everything");
    CHECK(back.evaluation.samples == 57);
    CHECK(back.altitude.reference == sprout::AltitudeReference::terrain);
    REQUIRE(back.threats.size() == 4);
    CHECK(back.threats[0].hard_radius == 40.0);
    CHECK(back.zones[0].radii.hard == 40.0);
    CHECK(back.zones[0].radii.danger == 90.0);
    CHECK(back.threats[1].shape == sprout::ThreatShape::cylinder);
    CHECK(back.threats[1].z_max == 350.0);
    CHECK(std::isinf(back.threats[2].z_min));
    CHECK(std::isinf(back.threats[2].z_max));
    CHECK(back.terrain_spec.synthetic.seed == 99);
  }
  SUBCASE("a DEM terrain placed in file order, with a relative file name") {
    // A 3 x 3 ESRI ASCII grid that GDAL reads; heights 0..40 m.
    dir.write("grid.asc",
              "ncols 3\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
              "0 10 20\n10 20 30\n20 30 40\n");
    const Scenario s = parse_text(R"({
      "start": [100, 100, 300], "target": [850, 750, 250],
      "terrain": {"type": "dem", "file": "grid.asc", "cell_size": 500, "origin": [0, 0]}
    })",
                                  dir.path());
    REQUIRE(s.terrain != nullptr);
    CHECK(std::filesystem::path(s.terrain_spec.dem.file) == (dir.path() / "grid.asc"));
    CHECK(s.terrain->rows() == 3);
    CHECK(s.terrain->cols() == 3);
    CHECK(s.terrain->cell_size() == 500);
    const json j = sprout::scenario_to_json(s);
    const Scenario back = sprout::parse_scenario(j, dir.path());
    check_same(s, back);
  }
}

TEST_CASE("scenario: a valid cylinder threat parses") {
  const Scenario s = parse_text(R"({"threats": [
      {"shape": "cylinder", "center": [500, 400], "radius": 20, "z_min": 0, "z_max": 350},
      {"shape": "cylinder", "center": [600, 600], "radius": 30},
      {"shape": "cylinder", "center": [100, 120], "radius": 20, "z_max": 200}
    ]})");
  REQUIRE(s.zones.size() == 3);
  CHECK(s.zones[0].shape == sprout::ThreatShape::cylinder);
  CHECK(s.zones[0].center.x() == 500);
  CHECK(s.zones[0].center.y() == 400);
  CHECK(s.zones[0].z_min == 0);
  CHECK(s.zones[0].z_max == 350);
  const auto r20 = expected_radii(20, 20, 10), r30 = expected_radii(30, 20, 10);
  CHECK(s.zones[0].radii.hard == doctest::Approx(r20.hard));
  CHECK(s.zones[0].radii.danger == doctest::Approx(r20.danger));
  CHECK(s.zones[1].radii.hard == doctest::Approx(r30.hard));
  CHECK(std::isinf(s.zones[1].z_min));
  CHECK(std::isinf(s.zones[1].z_max));
  // The third one stands 20 m beside the start horizontally, but ends at 200 m, below it.
  double l = 0;
  CHECK_FALSE(s.zones[2].distance(s.start, l));
  CHECK(s.zones[0].distance(Vec3(500, 430, 100), l));
  CHECK(l == doctest::Approx(30));
}

TEST_CASE("scenario: a terrain-referenced altitude band reads height above ground") {
  // Hills at most 50 m high: start (300 m) and target (250 m) stay 200..300 m above the ground.
  const Scenario s = parse_text(R"({
    "altitude": {"reference": "terrain"},
    "terrain": {"type": "synthetic", "seed": 5, "cell_size": 10, "hills": 4, "max_height": 50}
  })");
  REQUIRE(s.terrain != nullptr);
  CHECK(s.altitude.reference == sprout::AltitudeReference::terrain);
  const double g = s.ground(s.start.x(), s.start.y());
  CHECK(s.altitude_of(s.start) == doctest::Approx(s.start.z() - g));
  CHECK(s.altitude_of(Vec3(500, 500, 300)) == doctest::Approx(300 - s.ground(500, 500)));

  // On a 2 x 2 grid whose centre is at least 150 / 4 = 37.5 m high, z = 130 is at most 92.5 m
  // above the ground: inside an absolute band [100, 400], outside a terrain-referenced one.
  const char* low = R"({
    "bounds": {"x": [0, 10], "y": [0, 10], "z": [0, 400]},
    "start": [5, 5, 130], "target": [5, 6, 300],
    "altitude": {"reference": "terrain"},
    "terrain": {"type": "synthetic", "seed": 8, "cell_size": 10, "hills": 1, "max_height": 150}
  })";
  REQUIRE(one_hill_terrain(8, 150).height(5, 5) >= 37.5 - 1e-3);
  check_refused(json::parse(low), "start", {"outside altitude"});
}

TEST_CASE("scenario: a synthetic terrain scenario parses and covers the box") {
  const Scenario s = parse_text(R"({
    "terrain": {"type": "synthetic", "seed": 7, "cell_size": 10, "hills": 3, "max_height": 200}
  })");
  REQUIRE(s.terrain != nullptr);
  CHECK(s.terrain_spec.kind == sprout::TerrainKind::synthetic);
  CHECK(s.terrain_spec.synthetic.seed == 7);
  CHECK(s.terrain_spec.synthetic.hills == 3);
  CHECK(s.terrain->cell_size() == 10);
  CHECK(s.terrain->cols() == static_cast<std::size_t>(std::ceil(1045.0 / 10)) + 1);
  CHECK(s.terrain->rows() == static_cast<std::size_t>(std::ceil(879.0 / 10)) + 1);
  CHECK(s.terrain->max_height() == doctest::Approx(200).epsilon(1e-6));
  CHECK(s.terrain->min_height() == doctest::Approx(0));
  CHECK(s.terrain->origin_x() == 0);
  CHECK(s.terrain->origin_y() == 0);
  // "none" is accepted, too.
  CHECK(parse_text(R"({"terrain": {"type": "none"}})").terrain == nullptr);
}

TEST_CASE("scenario: resolve_scenario knows 'paper' and names an unknown one") {
  CHECK(sprout::resolve_scenario("paper").name == "paper");
  try {
    sprout::resolve_scenario("nonesuch");
    FAIL_CHECK("'nonesuch' was resolved");
  } catch (const InputError& e) {
    CHECK(e.field() == "scenario");
    CHECK(contains(e.what(), "nonesuch"));
    CHECK(contains(e.what(), "paper"));
  }
  CHECK_THROWS_AS(sprout::builtin_scenario_document("nonesuch"), InputError);
}

TEST_CASE("scenario: examples/scenarios/paper.json is the built-in paper scenario") {
  const auto file =
      std::filesystem::path(SPROUT_SOURCE_DIR) / "examples" / "scenarios" / "paper.json";
  REQUIRE_MESSAGE(std::filesystem::exists(file),
                  "examples/scenarios/paper.json does not exist yet (it should hold the text of "
                  "the built-in 'paper' scenario, builtin_scenarios.cpp)");
  const Scenario from_file = sprout::load_scenario_file(file);
  const Scenario builtin = sprout::resolve_scenario("paper");
  check_same(from_file, builtin);
}
