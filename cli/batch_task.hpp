#pragma once
// A manifest's task as the plan it stands for: its fields as `sprout plan`'s options (PlanJob),
// and the errors of preparing it named by the manifest's own fields, so that a bad task is
// reported as "tasks.jsonl line 3: seeder: ...".
#include <map>
#include <memory>
#include <string>

#include "plan_run.hpp"
#include "sprout/batch/manifest.hpp"

namespace sprout::cli {

// Each scenario of a batch loaded once; read-only once loaded, so that jobs share it.
using ScenarioCache = std::map<std::string, std::shared_ptr<const Scenario>>;

// Loads every scenario the valid tasks name into the cache; a scenario that does not load makes
// its entries invalid (field "scenario").
void load_task_scenarios(Manifest& manifest, ScenarioCache& cache);

// Prepares every valid task's plan once, marking those that cannot be made invalid with the
// manifest field at fault: nothing runs before the whole manifest is known good.
void check_task_plans(Manifest& manifest, const ScenarioCache& cache);

// The plan job of a task; threads: those of the plan when the task sets none.
PlanJob task_plan_job(const BatchTask& task, const ScenarioCache& cache, std::size_t threads);

// An error of preparing a task's plan in the manifest's words.
ManifestError manifest_error(const InputError& error);

}  // namespace sprout::cli
