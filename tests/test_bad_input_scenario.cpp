// Bad-input catalogue, scenario files: each entry is refused by validate, eval and plan with exit
// 2, one error line naming the field, and no output file (docs/reliability.md lists them all).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "bad_input.hpp"

namespace {

using sprout::test::BadInput;
using sprout::test::check_scenario_catalogue;

}  // namespace

TEST_CASE("bad input: malformed JSON") {
  check_scenario_catalogue({
      {"cut off mid-object", "{\"uav\": {\"speed\": 20,\n", {"scenario", "not valid JSON"}},
      {"a trailing comma", R"({"uav": {"speed": 20,}})", {"scenario", "not valid JSON"}},
      {"an empty file", "", {"scenario", "not valid JSON"}},
      {"not JSON at all", "speed = 20\n", {"scenario", "not valid JSON"}},
      {"a comment", "// the paper\n{}", {"scenario", "not valid JSON"}},
      {"invalid UTF-8 in a string", "{\"name\": \"\xff\xfe\"}", {"scenario", "not valid JSON"}},
      {"two documents", "{} {}", {"scenario", "not valid JSON"}},
      {"an array, not an object", "[1, 2]", {"scenario", "JSON object", "array"}},
  });
}

TEST_CASE("bad input: unknown and misspelt fields") {
  check_scenario_catalogue({
      {"an unknown top-level field", R"({"foo": 1})", {"foo", "unknown field"}},
      {"a misspelt top-level field", R"({"treats": []})", {"treats", "'threats'"}},
      {"a misspelt uav field", R"({"uav": {"sped": 20}})", {"uav.sped", "'speed'"}},
      {"a misspelt altitude field", R"({"altitude": {"minn": 100}})", {"altitude.minn", "'min'"}},
      {"a misspelt threat field",
       R"({"threats": [{"center": [500, 500, 300], "radius": 20, "hard_radiuss": 40}]})",
       {"threats[0].hard_radiuss", "'hard_radius'"}},
      {"a misspelt terrain field",
       R"({"terrain": {"type": "synthetic", "max_heigth": 50}})",
       {"terrain.max_heigth", "'max_height'"}},
      {"an unknown evaluation field",
       R"({"evaluation": {"steps": 5}})",
       {"evaluation.steps", "unknown field"}},
      {"an empty field name", R"({"": 1})", {"\"\"", "unknown field"}},
      // The key holds a real newline; the error line shows it escaped and stays one line.
      {"a field name with a newline", R"({"a\nb": 1})", {"a\\nb", "unknown field"}},
  });
}

TEST_CASE("bad input: wrong types") {
  check_scenario_catalogue({
      {"a number as a string", R"({"uav": {"speed": "20"}})", {"uav.speed", "expected a number"}},
      {"a number as an array",
       R"({"weights": {"length": [1]}})",
       {"weights.length", "expected a number", "array"}},
      {"a number as a boolean",
       R"({"altitude": {"min": true}})",
       {"altitude.min", "expected a number"}},
      {"a point as a number", R"({"start": 5})", {"start", "[x, y, z]"}},
      {"a point with two numbers", R"({"target": [850, 750]})", {"target", "three numbers"}},
      {"a string in a point", R"({"start": [100, "a", 300]})", {"start[1]", "expected a number"}},
      {"a range with three numbers",
       R"({"bounds": {"x": [0, 500, 1000]}})",
       {"bounds.x", "two numbers"}},
      {"threats as an object", R"({"threats": {}})", {"threats", "array"}},
      {"a threat as a number", R"({"threats": [5]})", {"threats[0]", "JSON object"}},
      {"a section as a boolean", R"({"uav": true})", {"uav", "JSON object"}},
      {"a fractional sample count",
       R"({"evaluation": {"samples": 2.5}})",
       {"evaluation.samples", "whole number"}},
      {"an enumeration as a number",
       R"({"altitude": {"reference": 1}})",
       {"altitude.reference", "expected a string"}},
      {"an unknown enumeration value",
       R"({"altitude": {"reference": "relative"}})",
       {"altitude.reference", "relative"}},
      {"an unknown threat shape",
       R"({"threats": [{"shape": "cube", "center": [1, 2, 3], "radius": 1}]})",
       {"threats[0].shape", "cube"}},
      {"an unknown terrain type", R"({"terrain": {"type": "lidar"}})", {"terrain.type", "lidar"}},
      {"a threat without a radius",
       R"({"threats": [{"center": [500, 500, 300]}]})",
       {"threats[0].radius", "required"}},
  });
}

TEST_CASE("bad input: NaN, infinity and overflowing numbers") {
  check_scenario_catalogue({
      // JSON has no NaN or Infinity: the parser refuses them, naming the file.
      {"NaN", R"({"uav": {"speed": NaN}})", {"scenario", "not valid JSON"}},
      {"Infinity", R"({"uav": {"speed": Infinity}})", {"scenario", "not valid JSON"}},
      {"-Infinity in a point",
       R"({"start": [100, -Infinity, 300]})",
       {"scenario", "not valid JSON"}},
      {"1e999", R"({"uav": {"speed": 1e999}})", {"scenario", "1e999"}},
      {"-1e999 in a point", R"({"start": [100, -1e999, 300]})", {"scenario", "1e999"}},
      {"1e999 as a count", R"({"evaluation": {"samples": 1e999}})", {"scenario", "1e999"}},
  });
}

TEST_CASE("bad input: negative or zero radii, speed, samples and threat_step") {
  const std::string at = R"("center": [500, 500, 300])";
  check_scenario_catalogue({
      {"a zero threat radius",
       R"({"threats": [{)" + at + R"(, "radius": 0}]})",
       {"threats[0].radius", "must be positive"}},
      {"a negative threat radius",
       R"({"threats": [{)" + at + R"(, "radius": -5}]})",
       {"threats[0].radius", "must be positive", "-5"}},
      {"a zero hard radius",
       R"({"threats": [{)" + at + R"(, "radius": 20, "hard_radius": 0}]})",
       {"threats[0].hard_radius", "must be positive"}},
      {"a negative danger radius",
       R"({"threats": [{)" + at + R"(, "radius": 20, "danger_radius": -1}]})",
       {"threats[0].danger_radius", "must be positive"}},
      {"a danger radius below the hard radius",
       R"({"threats": [{)" + at + R"(, "radius": 20, "hard_radius": 50, "danger_radius": 40}]})",
       {"threats[0].danger_radius", "hard_radius"}},
      {"a zero speed", R"({"uav": {"speed": 0}})", {"uav.speed", "must be positive"}},
      {"a negative speed", R"({"uav": {"speed": -20}})", {"uav.speed", "must be positive"}},
      {"a zero safe radius",
       R"({"uav": {"safe_radius": 0}})",
       {"uav.safe_radius", "must be positive"}},
      {"a negative safe radius",
       R"({"uav": {"safe_radius": -10}})",
       {"uav.safe_radius", "must be positive"}},
      {"a zero yaw limit", R"({"uav": {"max_yaw_deg": 0}})", {"uav.max_yaw_deg", "(0, 180]"}},
      {"a pitch limit over 90",
       R"({"uav": {"max_pitch_deg": 91}})",
       {"uav.max_pitch_deg", "(0, 90]"}},
      {"zero samples", R"({"evaluation": {"samples": 0}})", {"evaluation.samples", "at least 2"}},
      {"one sample", R"({"evaluation": {"samples": 1}})", {"evaluation.samples", "at least 2"}},
      {"negative samples",
       R"({"evaluation": {"samples": -3}})",
       {"evaluation.samples", "at least 2"}},
      {"a zero threat_step",
       R"({"evaluation": {"threat_step": 0}})",
       {"evaluation.threat_step", "must be positive"}},
      {"a negative threat_step",
       R"({"evaluation": {"threat_step": -1}})",
       {"evaluation.threat_step", "must be positive"}},
      {"a negative weight",
       R"({"weights": {"length": -1}})",
       {"weights.length", "must not be negative"}},
      {"a zero terrain cell",
       R"({"terrain": {"type": "synthetic", "cell_size": 0}})",
       {"terrain.cell_size", "must be positive"}},
      {"a negative DEM cell",
       R"({"terrain": {"type": "dem", "file": "x.tif", "cell_size": -1}})",
       {"terrain.cell_size", "must be positive"}},
      {"a cylinder whose top is below its bottom",
       R"({"threats": [{"shape": "cylinder", "center": [500, 500], "radius": 20,
                        "z_min": 300, "z_max": 100}]})",
       {"threats[0].z_max", "above z_min"}},
  });
}

TEST_CASE("bad input: altitude band and bounds out of order") {
  check_scenario_catalogue({
      {"h_min equal to h_max",
       R"({"altitude": {"min": 400, "max": 400}})",
       {"altitude.min", "below altitude.max"}},
      {"h_min above h_max",
       R"({"altitude": {"min": 500, "max": 400}})",
       {"altitude.min", "below altitude.max"}},
      {"bounds.x inverted", R"({"bounds": {"x": [1045, 0]}})", {"bounds.x", "low < high"}},
      {"bounds.y empty", R"({"bounds": {"y": [5, 5]}})", {"bounds.y", "low < high"}},
      {"bounds.z inverted", R"({"bounds": {"z": [400, 0]}})", {"bounds.z", "low < high"}},
  });
}

TEST_CASE("bad input: start and target") {
  check_scenario_catalogue({
      {"start outside the bounds",
       R"({"start": [2000, 100, 300]})",
       {"start", "outside the bounds box"}},
      {"target outside the bounds",
       R"({"target": [850, 750, 500]})",
       {"target", "outside the bounds box"}},
      {"start below the altitude band",
       R"({"start": [100, 100, 50]})",
       {"start", "outside altitude"}},
      {"target above the altitude band",
       R"({"altitude": {"max": 350}, "target": [850, 750, 360]})",
       {"target", "outside altitude"}},
      // 30 m above the centre of an R_o = 20 threat: inside its derived hard radius 33.3 m.
      {"start inside a threat's hard radius",
       R"({"threats": [{"center": [400, 450, 300], "radius": 20}], "start": [400, 450, 330]})",
       {"start", "hard radius", "threats[0]"}},
      {"target inside a cylinder's hard radius",
       R"({"threats": [{"shape": "cylinder", "center": [860, 750], "radius": 20}]})",
       {"target", "hard radius", "threats[0]"}},
      // A 10 m box whose one generated hill is 2000 m high: the terrain under (5, 5) is at least
      // a quarter of that (the bilinear centre of a 2 x 2 grid whose highest node is 2000).
      {"start under the terrain",
       R"({"bounds": {"x": [0, 10], "y": [0, 10], "z": [0, 400]},
           "start": [5, 5, 300], "target": [6, 6, 300],
           "terrain": {"type": "synthetic", "seed": 3, "cell_size": 10, "hills": 1,
                       "max_height": 2000}})",
       {"start", "below the terrain"}},
      {"start equal to target",
       R"({"target": [100, 100, 300]})",
       {"target", "must differ from start"}},
  });
}
