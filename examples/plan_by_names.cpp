// A plan set up by names, as the command line and the Python module set theirs up: a PlanSetup
// of names and values, validate(), build_plan() through the registries (sprout's own seeders,
// and pagmo's where built), plan_path, and the report every front end prints. Built as
// build/bin/example_plan_by_names; the test suite runs it, and it exits 1 when a check fails.
#include <cstdio>
#include <iostream>
#include <memory>

#include "sprout/extension/pagmo_module.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_report.hpp"

int main() {
  sprout::SeederRegistry seeders = sprout::builtin_seeder_registry();
  sprout::add_pagmo_seeders(seeders);  // pagmo:* too, when sprout is built with pagmo2
  const sprout::RefinerRegistry refiners = sprout::builtin_refiner_registry();

  sprout::PlanSetup setup;  // the defaults of `sprout plan`: mspgpp, then nlopt (SLSQP)
  setup.seed = 3;
  setup.iterations = 40;
  setup.add_setting("step=25");                 // as --set step=25
  setup.add_setting("refine.xtol_rel=0.0001");  // as --set refine.xtol_rel=0.0001
  setup.validate();                             // throws InputError("iterations", ...) and so on
  const sprout::PlanAssembly plan = sprout::build_plan(setup, seeders, refiners);

  const auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  const sprout::Problem problem{std::make_shared<const sprout::Objective>(scenario), plan.spline};
  const sprout::PlanResult result =
      sprout::plan_path(problem, *plan.seeder, plan.refiner.get(), plan.request);
  const sprout::PlanLabels labels = sprout::plan_labels(setup, plan, scenario->name);
  const nlohmann::json report = sprout::plan_report_json(result, labels, *problem.objective);
  std::cout << sprout::plan_summary_text(result, labels);  // the line `sprout plan` prints

  try {
    setup.iterations = 0;
    setup.validate();
    return 1;
  } catch (const sprout::InputError& e) {
    std::printf("refused: %s\n", e.what());  // "iterations: must be between 1 and 10000000"
  }
  const bool ok = result.found() && report.at("refiner") == "nlopt:LD_SLSQP" &&
                  report.at("options").at("step") == 25 && report.contains("weights");
  std::printf(ok ? "OK: planned by names\n" : "FAILED\n");
  return ok ? 0 : 1;
}
