// The `sprout` command line over the shared DEM (../shared/data; skipped without it): validate
// and eval read the real terrain.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "sprout/scenario/terrain_sources.hpp"
#include "test_support.hpp"

namespace {

using nlohmann::json;
using namespace sprout::test;

}  // namespace

TEST_CASE("cli: validate and eval a scenario over the shared DEM") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  TempDir dir;
  // The terrain as the test reads it, to place the endpoints above its highest point.
  sprout::DemSpec spec;
  spec.file = std::filesystem::absolute(dem).string();
  spec.cell_size = 1.0;
  const auto field = sprout::read_dem(spec);
  const double top = field.max_height();
  const double cols = static_cast<double>(field.cols()), rows = static_cast<double>(field.rows());
  REQUIRE(cols > 300);
  REQUIRE(rows > 300);
  const double z_start = std::ceil(top) + 60, z_target = std::ceil(top) + 40;
  const json scenario = {
      {"bounds", {{"x", {0, cols - 1}}, {"y", {0, rows - 1}}, {"z", {0, z_start + 100}}}},
      {"start", {100, 100, z_start}},
      {"target", {cols - 200, rows - 150, z_target}},
      {"altitude", {{"min", 0}, {"max", z_start + 100}}},
      {"threats", json::array()},  // none: the default would be the paper's four spheres
      {"terrain", {{"type", "dem"}, {"file", spec.file}, {"cell_size", 1}}}};
  const auto file = dir.write("dem-scenario.json", scenario.dump(2));

  Run r = run_sprout(dir, "validate " + quoted(file.string()));
  check_clean(r);
  CAPTURE(r.out);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "is valid"));
  CHECK(contains(r.out, std::to_string(field.cols()) + " x " + std::to_string(field.rows())));

  r = run_sprout(dir, "validate " + quoted(file.string()) + " --json");
  check_clean(r);
  CHECK(r.code == 0);
  const json summary = parse_json(r.out);
  CHECK(summary.at("terrain").at("rows") == field.rows());
  CHECK(summary.at("terrain").at("cols") == field.cols());
  CHECK(summary.at("terrain").at("max_height").get<double>() == doctest::Approx(top));

  r = run_sprout(dir, "eval " + quoted(file.string()) + " --straight");
  check_clean(r);
  CHECK(r.code == 0);
  const json report = parse_json(r.out);
  CAPTURE(report.dump(2));
  const double dx = cols - 300, dy = rows - 250, dz = z_target - z_start;
  const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
  CHECK(report.at("feasible") == true);
  CHECK(report.at("infeasible").empty());
  const auto& cost = report.at("cost");
  CHECK(cost.at("length").get<double>() == doctest::Approx(length).epsilon(1e-9));
  CHECK(cost.at("altitude").get<double>() == doctest::Approx(0.5 * std::fabs(dz)).epsilon(1e-9));
  CHECK(cost.at("threat").get<double>() == 0);
  REQUIRE(cost.at("total").is_number());
  const double sum = cost.at("length").get<double>() + cost.at("altitude").get<double>() +
                     cost.at("threat").get<double>() + cost.at("maneuver").get<double>();
  CHECK(cost.at("total").get<double>() == doctest::Approx(sum).epsilon(1e-12));
  CHECK(report.at("safety").at("min_terrain_clearance").get<double>() >=
        std::min(z_start, z_target) - top - 1e-6);

  // The example scenario over the same DEM, which names it relative to its own folder.
  const auto example =
      std::filesystem::path(SPROUT_SOURCE_DIR) / "examples" / "scenarios" / "paper-dem.json";
  REQUIRE(std::filesystem::exists(example));
  r = run_sprout(dir, "validate " + quoted(example.string()));
  check_clean(r);
  CAPTURE(r.out);
  CHECK(r.code == 0);
  CHECK(contains(r.out, std::to_string(field.cols()) + " x " + std::to_string(field.rows())));
}
