#pragma once
// One plan as `sprout plan` makes it, from the scenario and the set-up to the result JSON, in
// steps that the plan command and `sprout batch run` share: prepare (load, resolve and check
// everything; no planning yet), plan, report. A batch task therefore plans, fails and reports
// exactly as `sprout plan` with the same options does.
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "scenario_overrides.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/report/plan_report.hpp"

namespace sprout::cli {

struct PlanJob {
  std::string scenario = "paper";  // a file or a built-in name
  PlanSetup setup;
  std::vector<std::string> settings;  // --set name=value, refine.name=value
  ScenarioOverrides overrides;        // its plugins are the --plugin files
  // When set, the scenario already loaded (a batch loads each file once); `scenario` is then
  // only its name in messages.
  std::shared_ptr<const Scenario> loaded;
};

struct PreparedPlan {
  std::shared_ptr<const Scenario> scenario;
  PlanSetup setup;  // with the settings added
  PlanAssembly plan;
  std::shared_ptr<Objective> objective;
  PlanLabels labels;
};

// Everything but the planning: throws InputError, in the command line's words, for whatever the
// job gets wrong (an unknown seeder, refiner, option or weight, a missing scenario file).
PreparedPlan prepare_plan(const PlanJob& job);

// plan_path() over the prepared plan, under `control` (may be null). time_limit: seconds the
// plan may take (0: none), already net of whatever the caller reserves.
PlanResult run_prepared_plan(PreparedPlan& prepared, RunControl* control, double time_limit);

// The result JSON `sprout plan --out` writes (without the "mission" a mission export adds).
nlohmann::json prepared_plan_report(const PreparedPlan& prepared, const PlanResult& result);

}  // namespace sprout::cli
