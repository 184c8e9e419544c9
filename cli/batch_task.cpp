#include "batch_task.hpp"

#include <cstdio>

#include "sprout/base/input_error.hpp"

namespace sprout::cli {
namespace {

std::string weight_text(double w) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", w);
  return buffer;
}

}  // namespace

void load_task_scenarios(Manifest& manifest, ScenarioCache& cache) {
  std::map<std::string, std::string> failed;  // source -> why
  for (auto& e : manifest.entries) {
    if (!e.task) continue;
    const std::string& source = e.task->scenario_source;
    if (!cache.count(source) && !failed.count(source)) {
      try {
        cache[source] = load_scenario(source, ScenarioOverrides{});
      } catch (const InputError& error) {
        failed[source] = error.what();
      }
    }
    if (const auto f = failed.find(source); f != failed.end()) {
      e.error = ManifestError{"scenario", "'" + e.task->scenario + "' does not load: " + f->second};
      e.task.reset();
    }
  }
}

ManifestError manifest_error(const InputError& error) {
  std::string field = error.field();
  if (field.rfind("--", 0) == 0) field = field.substr(2);
  for (char& c : field) {
    if (c == '-') c = '_';
  }
  if (field.rfind("set", 0) == 0) return {"set", error.what()};  // which setting, in its words
  if (field.rfind("weight", 0) == 0) return {"weights", error.problem()};
  if (field.empty()) return {"line", error.problem()};
  return {field, error.problem()};
}

void check_task_plans(Manifest& manifest, const ScenarioCache& cache) {
  for (auto& e : manifest.entries) {
    if (!e.task) continue;
    try {
      (void)prepare_plan(task_plan_job(*e.task, cache, 1));
    } catch (const InputError& error) {
      e.error = manifest_error(error);
      e.task.reset();
    }
  }
}

PlanJob task_plan_job(const BatchTask& t, const ScenarioCache& cache, std::size_t threads) {
  PlanJob job;
  job.scenario = t.scenario;
  job.loaded = cache.at(t.scenario_source);
  job.setup.seeder = t.seeder;
  job.setup.refiner = t.refine;
  job.setup.seed = t.seed;
  job.setup.iterations = t.iterations;
  job.setup.evaluations = t.evaluations;
  job.setup.time_limit = t.time_limit;
  job.setup.threads = t.threads ? t.threads : threads;
  job.settings = t.settings;
  for (const auto& [term, weight] : t.weights) {
    job.overrides.weight.push_back(term + "=" + weight_text(weight));
  }
  return job;
}

}  // namespace sprout::cli
