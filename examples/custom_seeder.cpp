// A seeder of your own (DetourSeeder, detour_seeder.hpp), registered beside sprout's and run
// through the same pipeline as `sprout plan`: seed, refine with NLopt, accept by exact Z. Built
// as build/bin/example_custom_seeder; the test suite runs it, and it exits 1 when the plan fails.
#include <cstdio>
#include <memory>

#include "detour_seeder.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

int main() {
  // sprout's seeders and the user's in one registry: a name picks either.
  sprout::SeederRegistry seeders = sprout::builtin_seeder_registry();
  seeders.add(detour_seeder_info());
  sprout::OptionValues options = seeders.default_options("detour");
  options.assign("max_offset=450");  // what `--set max_offset=450` does

  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  const sprout::Problem problem{std::make_shared<const sprout::Objective>(scenario),
                                sprout::SplineSpec{12, 3}};
  const sprout::RefinerRegistry refiners = sprout::builtin_refiner_registry();
  const auto refiner =
      refiners.create("nlopt:LD_SLSQP", refiners.default_options("nlopt:LD_SLSQP"));
  sprout::PlanRequest request;
  request.seeding = {/*seed=*/7, sprout::Budget{300, 0, 0}, /*candidates=*/3};

  const auto seeder = seeders.create("detour", options);
  const sprout::PlanResult r = sprout::plan_path(problem, *seeder, refiner.get(), request);
  if (!r.found()) {
    std::printf("detour: %s\n", r.failure_reason().c_str());
    return 1;
  }
  const sprout::Candidate& seed = r.seeding.candidates.front();
  const sprout::Candidate& best = r.candidates.front();
  std::printf("detour seeder: %zu iterations, %zu feasible offers kept, best seed Z = %.2f\n",
              r.seeding.iterations, r.seeding.candidates.size(), seed.evaluation.total);
  std::printf("after refinement (nlopt:LD_SLSQP): Z = %.2f, feasible %s, length %.1f m\n",
              best.evaluation.total, best.evaluation.feasible ? "yes" : "no",
              best.evaluation.term("length"));
  if (!best.evaluation.feasible || best.evaluation.total > seed.evaluation.total) return 1;
  std::printf("OK: the user's seeder planned a feasible path through sprout's pipeline\n");
  return 0;
}
