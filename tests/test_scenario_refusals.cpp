// Scenarios refused: the bad-input catalogue. Every refusal is an InputError naming the dotted
// field and the problem (docs/scenario-format.md).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "scenario_checks.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/scenario/scenario.hpp"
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

}  // namespace

TEST_CASE("scenario: unknown and misspelt fields are named with a hint") {
  check_catalogue({
      {R"({"foo": 1})", "foo", {"unknown field"}},
      {R"({"treats": []})", "treats", {"unknown field", "'threats'"}},
      {R"({"uav": {"sped": 20}})", "uav.sped", {"unknown field", "'speed'"}},
      {R"({"altitude": {"minn": 100}})", "altitude.minn", {"unknown field", "'min'"}},
      {R"({"bounds": {"w": [0, 1]}})", "bounds.w", {"unknown field"}},
      {R"({"evaluation": {"sample": 50}})", "evaluation.sample", {"'samples'"}},
      {R"({"threats": [{"center": [500, 500, 300], "radius": 20, "hard_radiuss": 40}]})",
       "threats[0].hard_radiuss",
       {"unknown field", "'hard_radius'"}},
      {R"({"terrain": {"type": "synthetic", "max_heigth": 50}})",
       "terrain.max_heigth",
       {"unknown field", "'max_height'"}},
  });
}

TEST_CASE("scenario: wrong types and wrong array sizes are named") {
  check_catalogue({
      {R"({"uav": {"speed": "20"}})", "uav.speed", {"expected a number", "string"}},
      {R"({"start": 5})", "start", {"[x, y, z]"}},
      {R"({"target": "850,750,250"})", "target", {"[x, y, z]"}},
      {R"({"start": [100, 100]})", "start", {"three numbers"}},
      {R"({"start": [100, 100, 300, 4]})", "start", {"three numbers"}},
      {R"({"start": [100, "a", 300]})", "start[1]", {"expected a number"}},
      {R"({"bounds": {"x": [0, 500, 1000]}})", "bounds.x", {"two numbers"}},
      {R"({"bounds": {"y": [0]}})", "bounds.y", {"two numbers"}},
      {R"({"bounds": {"z": 400}})", "bounds.z", {"two numbers"}},
      {R"({"threats": [{"center": [500, 500], "radius": 20}]})",
       "threats[0].center",
       {"[x, y, z]"}},
      {R"({"threats": [{"center": [500, 500, 300]}]})", "threats[0].radius", {"required"}},
      {R"({"threats": [{"radius": 20}]})", "threats[0].center", {"required"}},
      {R"({"threats": [{"shape": "cylinder", "center": [500], "radius": 20}]})",
       "threats[0].center",
       {"[x, y]"}},
      {R"({"threats": [{"shape": "cylinder", "center": [500, 500, 300], "radius": 20}]})",
       "threats[0].center",
       {"[x, y]", "z_min", "3 values"}},
      {R"({"threats": {}})", "threats", {"array"}},
      {R"({"threats": [5]})", "threats[0]", {"JSON object"}},
      {R"({"uav": 5})", "uav", {"JSON object"}},
      {R"({"name": 5})", "name", {"expected a string"}},
      {R"({"altitude": {"reference": 1}})", "altitude.reference", {"expected a string"}},
      {R"({"evaluation": {"samples": 2.5}})", "evaluation.samples", {"whole number"}},
      {R"({"evaluation": {"samples": "100"}})", "evaluation.samples", {"expected a number"}},
  });
  check_refused(json::array({1, 2}), "scenario", {"JSON object"});
}

TEST_CASE("scenario: non-finite numbers are refused") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A document built in memory can hold non-finite numbers.
  check_refused(json{{"uav", {{"speed", inf}}}}, "uav.speed", {"finite"});
  check_refused(json{{"uav", {{"safe_radius", nan}}}}, "uav.safe_radius", {"finite"});
  check_refused(json{{"start", {100.0, -inf, 300.0}}}, "start[1]", {"finite"});
  check_refused(json{{"bounds", {{"x", {0.0, inf}}}}}, "bounds.x[1]", {"finite"});

  // In JSON text, nlohmann 3.11 refuses 1e999 while parsing, with json::out_of_range (406,
  // "number overflow"), not json::parse_error. Either way the file must be refused as an
  // InputError naming it (cost-model: bad input is exit 2, never an internal error).
  bool text_overflow_is_refused_by_parser = false;
  try {
    const json parsed = json::parse(R"({"uav": {"speed": 1e999}})");
    text_overflow_is_refused_by_parser = parsed.is_discarded();
  } catch (const json::exception&) {
    text_overflow_is_refused_by_parser = true;
  }
  sprout::test::TempDir dir;
  const auto file = dir.write("overflow.json", R"({"uav": {"speed": 1e999}})");
  try {
    sprout::load_scenario_file(file);
    FAIL_CHECK("a scenario with 1e999 was accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    if (text_overflow_is_refused_by_parser) {
      CHECK(e.field() == "scenario");
      CHECK(contains(what, file.string()));
    } else {
      CHECK(e.field() == "uav.speed");
      CHECK(contains(what, "finite"));
    }
  } catch (const std::exception& e) {
    FAIL_CHECK("1e999 in a scenario file escaped as a non-InputError (CLI exit 3): "
               << std::string(e.what()));
  }
}

TEST_CASE("scenario: signs and zeros and limits are refused naming the field") {
  check_catalogue({
      {R"({"threats": [{"center": [500, 500, 300], "radius": 0}]})",
       "threats[0].radius",
       {"must be positive"}},
      {R"({"threats": [{"center": [500, 500, 300], "radius": -5}]})",
       "threats[0].radius",
       {"must be positive", "-5"}},
      {R"({"threats": [{"center": [500, 500, 300], "radius": 20},
                       {"center": [600, 500, 300], "radius": -1}]})",
       "threats[1].radius",
       {"must be positive"}},
      {R"({"threats": [{"center": [500, 500, 300], "radius": 20, "hard_radius": 0}]})",
       "threats[0].hard_radius",
       {"must be positive"}},
      {R"({"uav": {"speed": 0}})", "uav.speed", {"must be positive"}},
      {R"({"uav": {"speed": -20}})", "uav.speed", {"must be positive"}},
      {R"({"uav": {"safe_radius": 0}})", "uav.safe_radius", {"must be positive"}},
      {R"({"uav": {"safe_radius": -10}})", "uav.safe_radius", {"must be positive"}},
      {R"({"uav": {"max_yaw_deg": 0}})", "uav.max_yaw_deg", {"(0, 180]"}},
      {R"({"uav": {"max_pitch_deg": 91}})", "uav.max_pitch_deg", {"(0, 90]"}},
      {R"({"weights": {"length": -1}})", "weights.length", {"must not be negative"}},
      {R"({"altitude": {"cost_per_meter": -0.5}})",
       "altitude.cost_per_meter",
       {"must not be negative"}},
      {R"({"evaluation": {"samples": 0}})", "evaluation.samples", {"at least 2"}},
      {R"({"evaluation": {"samples": 1}})", "evaluation.samples", {"at least 2"}},
      {R"({"evaluation": {"samples": -3}})", "evaluation.samples", {"at least 2"}},
      {R"({"evaluation": {"samples": 10000000}})", "evaluation.samples", {"limit", "100000"}},
      {R"({"evaluation": {"threat_step": 0}})", "evaluation.threat_step", {"must be positive"}},
      {R"({"evaluation": {"threat_step": -1}})", "evaluation.threat_step", {"must be positive"}},
      {R"({"evaluation": {"threat_step": 1e-9}})", "evaluation.threat_step", {"limit", "0.01"}},
      {R"({"altitude": {"min": 400, "max": 400}})", "altitude.min", {"below altitude.max"}},
      {R"({"altitude": {"min": 500, "max": 400}})", "altitude.min", {"below altitude.max"}},
      {R"({"bounds": {"x": [1045, 0]}})", "bounds.x", {"low < high"}},
      {R"({"bounds": {"y": [5, 5]}})", "bounds.y", {"low < high"}},
      {R"({"bounds": {"z": [400, 0]}})", "bounds.z", {"low < high"}},
      {R"({"terrain": {"type": "synthetic", "cell_size": 0}})",
       "terrain.cell_size",
       {"must be positive"}},
      {R"({"terrain": {"type": "synthetic", "hills": 0}})", "terrain.hills", {"between 1"}},
      {R"({"terrain": {"type": "synthetic", "seed": -1}})", "terrain.seed", {"negative"}},
  });
  // The accepted edges of the limits.
  CHECK(parse_text(R"({"evaluation": {"samples": 2}})").evaluation.samples == 2);
  CHECK(parse_text(R"({"evaluation": {"samples": 100000}})").evaluation.samples == 100000);
  CHECK(parse_text(R"({"evaluation": {"threat_step": 0.01}})").evaluation.threat_step == 0.01);
}

TEST_CASE("scenario: endpoints must be in the box and the band and clear of threats and apart") {
  check_catalogue({
      {R"({"start": [2000, 100, 300]})", "start", {"outside the bounds box"}},
      {R"({"start": [-1, 100, 300]})", "start", {"outside the bounds box"}},
      {R"({"target": [850, 750, 500]})", "target", {"outside the bounds box"}},
      {R"({"start": [100, 100, 50]})", "start", {"outside altitude", "[100, 400]"}},
      {R"({"target": [850, 750, 90]})", "target", {"outside altitude"}},
      {R"({"altitude": {"min": 310}})", "start", {"outside altitude"}},
      {R"({"altitude": {"max": 260}})", "start", {"outside altitude"}},
      // 30 m above the centre of an R_o = 20 threat, inside its hard radius 33.333.
      {R"({"threats": [{"center": [400, 450, 300], "radius": 20}], "start": [400, 450, 330]})",
       "start",
       {"hard radius", "threats[0]"}},
      {R"({"threats": [{"center": [400, 450, 300], "radius": 20},
                       {"center": [850, 750, 210], "radius": 30}]})",
       "target",
       {"hard radius", "threats[1]"}},
      // An explicit hard radius counts, too.
      {R"({"threats": [{"center": [100, 100, 200], "radius": 20, "hard_radius": 101}]})",
       "start",
       {"hard radius", "threats[0]"}},
      // A cylinder measures horizontally: 15 m off its axis is inside, whatever the height.
      {R"({"threats": [{"shape": "cylinder", "center": [115, 100], "radius": 20}]})",
       "start",
       {"hard radius", "threats[0]"}},
      {R"({"target": [100, 100, 300]})", "target", {"must differ from start"}},
  });
  // Just outside the hard radius is accepted: 34 m above an R_o = 20 threat (R_hard 33.333).
  const Scenario s = parse_text(R"({"threats": [{"center": [400, 450, 300], "radius": 20}],
                     "start": [400, 450, 334]})");
  CHECK((s.start - s.threats[0].center).norm() > s.zones[0].radii.hard);
}

TEST_CASE("scenario: danger radius below the hard radius is refused") {
  check_catalogue({
      // Both given.
      {R"({"threats": [{"center": [500, 500, 300], "radius": 20,
                        "hard_radius": 50, "danger_radius": 40}]})",
       "threats[0].danger_radius",
       {"hard_radius", "40"}},
      // Only the danger radius given, below the derived hard radius 33.333.
      {R"({"threats": [{"center": [500, 500, 300], "radius": 20, "danger_radius": 30}]})",
       "threats[0].danger_radius",
       {"hard radius"}},
  });
  // Equal radii are allowed.
  const Scenario s = parse_text(
      R"({"threats": [{"center": [500, 500, 300], "radius": 20,
                       "hard_radius": 50, "danger_radius": 50}]})");
  CHECK(s.zones[0].radii.hard == 50);
  CHECK(s.zones[0].radii.danger == 50);
  // A hard radius above the derived danger radius lifts the danger radius to it (cost-model §2).
  const Scenario t =
      parse_text(R"({"threats": [{"center": [500, 500, 300], "radius": 20, "hard_radius": 90}]})");
  CHECK(t.zones[0].radii.hard == 90);
  CHECK(t.zones[0].radii.danger == 90);
}

TEST_CASE("scenario: bad enumerations and cylinder ranges are named") {
  check_catalogue({
      {R"({"altitude": {"reference": "relative"}})",
       "altitude.reference",
       {"\"absolute\" or \"terrain\"", "relative"}},
      {R"({"threats": [{"shape": "cube", "center": [500, 500, 300], "radius": 20}]})",
       "threats[0].shape",
       {"\"sphere\" or \"cylinder\"", "cube"}},
      {R"({"terrain": {"type": "lidar"}})", "terrain.type", {"lidar"}},
      {R"({"terrain": {}})", "terrain.type", {"required"}},
      {R"({"terrain": {"type": 3}})", "terrain.type", {"expected a string"}},
      {R"({"threats": [{"shape": "cylinder", "center": [500, 500], "radius": 20,
                        "z_min": 200, "z_max": 200}]})",
       "threats[0].z_max",
       {"above z_min"}},
      {R"({"threats": [{"shape": "cylinder", "center": [500, 500], "radius": 20,
                        "z_min": 300, "z_max": 100}]})",
       "threats[0].z_max",
       {"above z_min"}},
      {R"({"terrain": {"type": "dem"}})", "terrain.file", {"required"}},
      {R"({"terrain": {"type": "dem", "file": ""}})", "terrain.file", {"required"}},
  });
}

TEST_CASE("scenario: a DEM terrain with a missing file names terrain.file") {
  sprout::test::TempDir dir;
  check_refused(json::parse(R"({"terrain": {"type": "dem", "file": "no-such-dem.tif"}})"),
                "terrain.file", {"no-such-dem.tif"}, dir.path());
  check_refused(
      json::parse(R"({"terrain": {"type": "dem", "file": "no-such-dem.tif", "origin": [0, 0]}})"),
      "terrain.origin", {"cell_size"}, dir.path());
}

TEST_CASE("scenario: an endpoint under the terrain is refused") {
  // A 2 x 2 grid (box 10 m, cell 10 m): its nodes are 0..max_height with the highest exactly
  // max_height, so the bilinear height at the centre is at least max_height / 4 = 500 m, above
  // the start at 300 m.
  const char* text = R"({
    "bounds": {"x": [0, 10], "y": [0, 10], "z": [0, 400]},
    "start": [5, 5, 300], "target": [6, 6, 300],
    "terrain": {"type": "synthetic", "seed": 3, "cell_size": 10, "hills": 1, "max_height": 2000}
  })";
  const auto field = one_hill_terrain(3, 2000);
  REQUIRE(field.height(5, 5) >= 500 - 1e-3);
  check_refused(json::parse(text), "start", {"below the terrain", "safe radius"});
}

TEST_CASE("scenario: load_scenario_file names the file on malformed JSON") {
  sprout::test::TempDir dir;
  const auto bad = dir.write("broken.json", "{ \"uav\": {\"speed\": 20,\n");
  try {
    sprout::load_scenario_file(bad);
    FAIL_CHECK("malformed JSON was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "scenario");
    CHECK(contains(e.what(), bad.string()));
    CHECK(contains(e.what(), "not valid JSON"));
  }
  const auto missing = dir.file("missing.json");
  try {
    sprout::load_scenario_file(missing);
    FAIL_CHECK("a missing file was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "scenario");
    CHECK(contains(e.what(), missing.string()));
  }
  // A valid file without a name is named after the file; resolve_scenario reads files, too.
  const auto good = dir.write("my-field.json", R"({"uav": {"speed": 25}})");
  const Scenario s = sprout::load_scenario_file(good);
  CHECK(s.name == "my-field");
  CHECK(s.uav.speed == 25);
  CHECK(sprout::resolve_scenario(good.string()).uav.speed == 25);
  // A field error inside a file still names the field.
  const auto unknown = dir.write("unknown.json", R"({"uav": {"sped": 20}})");
  CHECK_THROWS_WITH_AS(sprout::load_scenario_file(unknown), doctest::Contains("uav.sped"),
                       InputError);
}
