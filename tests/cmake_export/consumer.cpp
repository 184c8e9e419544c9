// A program built against the installed sprout package only: it evaluates the straight path of
// the built-in scenario, plans with MSPGPP and NLopt, reads a DEM, and checks what it gets.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sprout/base/version.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/scenario/terrain_sources.hpp"

int main() {
  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  auto objective = std::make_shared<const sprout::Objective>(scenario);
  const sprout::Evaluation straight =
      objective->evaluate(sprout::straight_path(*scenario, scenario->evaluation.samples));
  std::printf("sprout %s: straight path %s, length %.1f m\n", sprout::kVersion,
              straight.feasible ? "feasible" : "infeasible", straight.term("length"));

  const sprout::SeederRegistry seeders = sprout::builtin_seeder_registry();
  const sprout::RefinerRegistry refiners = sprout::builtin_refiner_registry();
  const auto seeder = seeders.create("mspgpp", seeders.default_options("mspgpp"));
  const auto refiner =
      refiners.create("nlopt:LD_SLSQP", refiners.default_options("nlopt:LD_SLSQP"));
  sprout::PlanRequest request;
  request.seeding = {/*seed=*/1, sprout::Budget{40, 0, 0}, /*candidates=*/2};
  const sprout::PlanResult r =
      sprout::plan_path({objective, sprout::SplineSpec{}}, *seeder, refiner.get(), request);
  if (straight.feasible || !r.found() || !r.refinement) return 1;
  const double seed_z = r.seeding.candidates.front().evaluation.total;
  const double z = r.candidates.front().evaluation.total;
  std::printf("mspgpp + nlopt:LD_SLSQP: seed Z %.2f, refined Z %.2f\n", seed_z, z);
  if (!std::isfinite(z) || z > seed_z) return 1;

  // A DEM is read by sprout's GDAL module, which a shared sprout loads from beside its core.
  const auto grid = std::filesystem::temp_directory_path() / "sprout-consumer-grid.asc";
  std::ofstream(grid) << "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 10\n1 2\n3 4\n";
  const sprout::HeightField dem = sprout::read_dem({grid.string(), 10.0, 0, 0});
  std::filesystem::remove(grid);
  std::printf("a 2 x 2 DEM: height %.1f at its centre\n", dem.height(5, 5));
  if (dem.height(5, 5) != 2.5) return 1;
  std::printf("consumer: OK\n");
  return 0;
}
