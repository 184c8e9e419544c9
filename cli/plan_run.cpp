#include "plan_run.hpp"

#include "library_words.hpp"
#include "plugin_options.hpp"
#include "sprout/refine/builtin_refiners.hpp"

namespace sprout::cli {

PreparedPlan prepare_plan(const PlanJob& job) {
  PreparedPlan p;
  p.setup = job.setup;
  for (const auto& s : job.settings) p.setup.add_setting(s);
  in_cli_words([&] { p.setup.validate(); });
  p.scenario = job.loaded ? job.loaded : load_scenario(job.scenario, job.overrides);
  load_scenario_plugins(*p.scenario);  // their seeders too
  const SeederRegistry registry = seeder_registry(job.overrides.plugins, {p.setup.seeder});
  p.plan = in_cli_words([&] { return build_plan(p.setup, registry, builtin_refiner_registry()); });
  p.objective = make_objective(p.scenario, job.overrides);
  p.labels = plan_labels(p.setup, p.plan, p.scenario->name);
  return p;
}

PlanResult run_prepared_plan(PreparedPlan& p, RunControl* control, double time_limit) {
  const Problem problem{p.objective, p.plan.spline};
  PlanRequest request = p.plan.request;
  request.control = control;
  if (time_limit > 0) request.time_limit = time_limit;
  return plan_path(problem, *p.plan.seeder, p.plan.refiner.get(), request);
}

nlohmann::json prepared_plan_report(const PreparedPlan& p, const PlanResult& result) {
  return plan_report_json(result, p.labels, *p.objective);
}

}  // namespace sprout::cli
