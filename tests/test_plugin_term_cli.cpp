// A plugin's cost term on the command line beyond --weight: a bound that lets pagmo's seeders use
// it, its weight in the scenario file, the scenario's own "plugins", and paths in heights above
// the terrain (eval --agl).
#include <doctest/doctest.h>

#include <cstdio>
#include <optional>

#include "cli_runner.hpp"
#include "dem_fixtures.hpp"
#include "sprout/extension/pagmo_module.hpp"

using namespace sprout::test;

namespace {

const std::string kClimbPlugin = SPROUT_EXAMPLE_PLUGIN;

// The paper's scenario with some top-level fields replaced, written to `dir`.
std::string paper_with(const TempDir& dir, const json& extra) {
  const Run base = run_sprout(dir, "validate paper --json");
  REQUIRE(base.code == 0);
  json scenario = parse_json(base.out).at("scenario");
  for (const auto& [key, value] : extra.items()) scenario[key] = value;
  return dir.write("scenario.json", scenario.dump()).string();
}

}  // namespace

TEST_CASE("plugin term cli: a pagmo seeder plans with a plugin term that gives its bound") {
  if (!sprout::pagmo_seeders_available()) {
    MESSAGE("SKIPPED: this build has no pagmo seeders");
    return;
  }
  TempDir dir;
  const Run r = run_sprout(dir, "plan paper --plugin " + quoted(kClimbPlugin) +
                                    " --seeder pagmo:pso --iterations 5 --refine none");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(parse_json(r.out).at("weights").at("climb_energy") == 10.0);
}

TEST_CASE("plugin term cli: the scenario weighs a plugin term and names its plugin") {
  TempDir dir;
  const std::string scenario =
      paper_with(dir, {{"weights", {{"climb_energy", 2.5}}}, {"plugins", {kClimbPlugin}}});
  // No --plugin: the scenario's "plugins" loads it; its weight replaces the plugin's 10.
  const Run r = run_sprout(dir, "eval " + quoted(scenario) + " --straight");
  check_clean(r);
  REQUIRE(r.code == 0);
  const json j = parse_json(r.out);
  CHECK(j.at("weights").at("climb_energy") == 2.5);
  CHECK(j.at("cost").contains("climb_energy"));

  const Run list = run_sprout(dir, "list --json --scenario " + quoted(scenario));
  REQUIRE(list.code == 0);
  bool listed = false;
  const json listed_terms = parse_json(list.out);
  for (const auto& t : listed_terms.at("cost_terms")) {
    if (t.at("name") == "climb_energy") listed = t.at("weight") == 2.5;
  }
  CHECK(listed);

  // validate builds the objective as plan does: the scenario's plugin, its weight.
  const Run valid = run_sprout(dir, "validate " + quoted(scenario));
  check_clean(valid);
  REQUIRE(valid.code == 0);
  CHECK(contains(valid.out, "climb_energy 2.5"));
  const Run valid_json = run_sprout(dir, "validate --json " + quoted(scenario));
  REQUIRE(valid_json.code == 0);
  CHECK(parse_json(valid_json.out).at("weights").at("climb_energy") == 2.5);

  // A weight for a term no loaded plugin has: one clean error naming the field, from eval and
  // from validate alike.
  const std::string orphan = paper_with(dir, {{"weights", {{"climb_energy", 2.5}}}});
  const Run bad = run_sprout(dir, "eval " + quoted(orphan) + " --straight");
  check_bad_input(bad, {"weights.climb_energy", "no cost term of that name"});
  check_bad_input(run_sprout(dir, "validate " + quoted(orphan)),
                  {"weights.climb_energy", "no cost term of that name"});
  // With the plugin given on the command line, the same file is valid.
  CHECK(run_sprout(dir, "validate " + quoted(orphan) + " --plugin " + quoted(kClimbPlugin)).code ==
        0);
}

TEST_CASE("plugin term cli: eval --agl reads z as heights above the terrain") {
  TempDir dir;
  // A flat DEM 30 m high under the paper's box: a height above it is z - 30 exactly.
  write_geotiff(dir.file("flat.tif"), GeoTiffSpec{2, 2, 30.0f, std::nullopt, 0});
  const std::string scenario = paper_with(
      dir, {{"terrain",
             {{"type", "dem"}, {"file", dir.file("flat.tif").string()}, {"cell_size", 1045}}}});
  const Run absolute = run_sprout(dir, "eval " + quoted(scenario) + " --straight --csv " +
                                           quoted(dir.file("absolute.csv").string()));
  CAPTURE(absolute.err);
  REQUIRE(absolute.code == 0);
  std::string agl_csv = "x,y,z\n";
  const std::vector<std::string> rows = lines_of(read_text(dir.file("absolute.csv")));
  REQUIRE(rows.size() > 2);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    double x = 0, y = 0, z = 0;
    REQUIRE(std::sscanf(rows[i].c_str(), "%lf,%lf,%lf", &x, &y, &z) == 3);
    char line[128];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", x, y, z - 30.0);
    agl_csv += line;
  }
  const std::string agl_file = dir.write("agl.csv", agl_csv).string();
  const Run agl =
      run_sprout(dir, "eval " + quoted(scenario) + " --path " + quoted(agl_file) + " --agl");
  check_clean(agl);
  REQUIRE(agl.code == 0);
  CHECK(parse_json(agl.out).at("cost").at("total") ==
        parse_json(absolute.out).at("cost").at("total"));
  // Without --agl the same file is 30 m too low: it does not even start at the start.
  const Run as_absolute =
      run_sprout(dir, "eval " + quoted(scenario) + " --path " + quoted(agl_file));
  check_bad_input(as_absolute, {"path", "is not the start"});
  check_bad_input(run_sprout(dir, "eval " + quoted(scenario) + " --straight --agl"), {"--agl"});
}
