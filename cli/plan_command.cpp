// `sprout plan [SCENARIO] --seeder NAME ...`: seed candidate paths, refine them, report the best
// and write the files a user asked for (result JSON, CSV, figure, mission files).
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "common_options.hpp"
#include "library_words.hpp"
#include "output.hpp"
#include "path_exports.hpp"
#include "plan_run.hpp"
#include "plugin_options.hpp"
#include "process_clock.hpp"
#include "run_watch.hpp"
#include "scenario_argument.hpp"
#include "scenario_overrides.hpp"
#include "scene_output.hpp"
#include "sprout/figures/plan_figure.hpp"
#include "sprout/figures/scene_plan.hpp"
#include "sprout/mission/mission_summary.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_report.hpp"

namespace sprout::cli {
namespace {

struct PlanOptions {
  std::string scenario = "paper";
  PlanSetup setup;
  std::vector<std::string> settings;  // --set name=value, refine.name=value
  ScenarioOverrides overrides;
  std::string svg, html;
  PathExportOptions exports;
  CommonOptions common;
};

std::string plan_figure(const Scenario& s, const PlanResult& r, const std::string& method) {
  PlanFigureData data;
  data.title = "sprout plan: " + s.name + " (" + method + ")";
  data.history = r.seeding.history;
  if (r.found()) {
    data.path = r.candidates.front().path;
    data.path_label = method;
    data.final_z = r.candidates.front().evaluation.total;
  } else if (!r.seeding.best_infeasible.empty()) {
    data.path = r.seeding.best_infeasible.front().path;
    data.path_label = "least infeasible path (no feasible path)";
  }
  if (r.refinement && r.seeding.found()) data.seed = r.seeding.candidates.front().path;
  return plan_figure_svg(s, data);
}

int run_plan(const PlanOptions& o) {
  PlanJob job;
  job.scenario = o.scenario;
  job.setup = o.setup;
  job.settings = o.settings;
  job.overrides = o.overrides;
  job.overrides.plugins = o.common.plugins;
  PreparedPlan prepared = prepare_plan(job);
  const auto& scenario = prepared.scenario;
  const PlanSetup& setup = prepared.setup;
  check_outputs(o.exports, *scenario, o.common, o.svg, o.html);

  RunWatch watch(o.common);
  const double time_limit = setup.time_limit > 0 ? plan_time_left(setup.time_limit) : 0;
  PlanResult result;
  watch.run([&] { result = run_prepared_plan(prepared, &watch.control(), time_limit); });

  const PlanLabels& labels = prepared.labels;
  const Objective& objective = *prepared.objective;
  nlohmann::json report = prepared_plan_report(prepared, result);
  std::vector<OutputFile> files;
  std::optional<MissionSummary> mission;
  if (result.found()) {
    files = path_export_files(o.exports, *scenario, result.candidates.front().path, &mission);
    if (mission) report["mission"] = mission_summary_json(*mission);
  } else if (!o.exports.requested().empty()) {
    summary_stream(o.common) << "no feasible path: the CSV and mission files were not written\n";
  }
  if (!o.svg.empty()) {
    files.push_back({"--svg", o.svg, plan_figure(*scenario, result, plan_method(labels))});
  }
  if (!o.html.empty()) {
    const std::string method = plan_method(labels);
    const std::string title = "sprout plan: " + scenario->name + " (" + method + ")";
    files.push_back(scene_output(o.html, objective, plan_scene(result, title, method)));
  }
  const std::string json_text = report.dump(2) + "\n";
  if (o.common.out_is_file()) files.push_back({"--out", o.common.out, json_text});
  write_files_atomically(files);
  // stdout holds the result JSON and nothing else: with --json, or when no --out names a file.
  if (o.common.json_on_stdout()) std::cout << json_text;
  summary_stream(o.common) << plan_summary_text(result, labels);
  if (mission) summary_stream(o.common) << mission_summary_line(*mission);
  return watch.exit_code(result.found() ? 0 : 1);
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  auto* command =
      app.add_subcommand("plan", "Plan a path: seed candidates, refine, report the best");
  add_scenario_argument(*command, o->scenario);
  command
      ->add_option("--seeder", o->setup.seeder, "Seeder: mspgpp, pgpp, pso, gwo, rrt (sprout list)")
      ->capture_default_str();
  command->add_option("--seed", o->setup.seed, "Random seed; the same seed gives the same result")
      ->capture_default_str();
  command->add_option("--iterations", o->setup.iterations, "Iterations (MaxIt; paper: 200)")
      ->capture_default_str();
  command
      ->add_option("--evaluations", o->setup.evaluations, "Budget of exact evaluations (0: none)")
      ->capture_default_str();
  command
      ->add_option("--time-limit", o->setup.time_limit,
                   "Wall-time limit of the whole plan, seconds (0: none); with refinement the "
                   "seeder gets half, the refiner the rest")
      ->capture_default_str();
  command->add_option("--candidates", o->setup.candidates, "Distinct candidates kept (k)")
      ->capture_default_str();
  command
      ->add_option("--control-points", o->setup.control_points, "B-spline control points per path")
      ->capture_default_str();
  command->add_option("--degree", o->setup.degree, "B-spline degree")->capture_default_str();
  command->add_option("--set", o->settings,
                      "Seeder option name=value, refiner option refine.name=value (repeatable)");
  command
      ->add_option("--refine", o->setup.refiner,
                   "Refiner: none, nlopt (SLSQP), nlopt:LD_MMA, ..., ipopt (sprout list)")
      ->capture_default_str();
  command
      ->add_option("--refine-time-limit", o->setup.refine_time_limit,
                   "Wall time per refined candidate, seconds (0: none)")
      ->capture_default_str();
  command
      ->add_option("--refine-within", o->setup.refine_within,
                   "Refine only candidates whose Z is within this fraction of the best one's (0: "
                   "all)")
      ->capture_default_str();
  command
      ->add_option("--refine-evaluations", o->setup.refine_evaluations,
                   "Evaluations per refined candidate")
      ->capture_default_str();
  command->add_option_function<std::size_t>(
      "--shortcut-evaluations", [o](std::size_t e) { o->setup.shortcut_evaluations = e; },
      "Exact evaluations of the control-point shortcut before each candidate's refinement "
      "(0: none; default: the refiner's, 200, ipopt 0)");
  command->add_option_function<std::size_t>(
      "--polish-evaluations", [o](std::size_t e) { o->setup.polish_evaluations = e; },
      "Exact evaluations of the waypoint polish of the best refined path (0: none; default 1000; "
      "only with as many control points as waypoints)");
  command
      ->add_option("--threads", o->setup.threads,
                   "Threads of the seeding and candidates refined at once (0: one per core); the "
                   "result is the same")
      ->capture_default_str();
  add_scenario_overrides(*command, o->overrides);
  command->add_option("--svg", o->svg, "Write a figure of the plan (SVG)");
  command->add_option("--html", o->html,
                      "Write a 3-D view of the plan: one self-contained web page (three.js)");
  add_path_export_options(*command, o->exports);
  add_common_options(*command, o->common,
                     {"Write the result JSON to this file (default, or -: stdout)",
                      "Print the result JSON on stdout (also with --out FILE)"});
  return {command, [o] { return run_plan(*o); }};
}

}  // namespace sprout::cli
