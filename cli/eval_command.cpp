// `sprout eval SCENARIO --path FILE`: the exact cost and safety report of a given path, and the
// same files `plan` writes for it (CSV, figure, mission files).
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common_options.hpp"
#include "output.hpp"
#include "path_exports.hpp"
#include "scenario_argument.hpp"
#include "scenario_overrides.hpp"
#include "scene_output.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/figures/plan_figure.hpp"
#include "sprout/io/evaluation_json.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/mission/geo_frame.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/report/plan_report.hpp"

namespace sprout::cli {
namespace {

struct EvalOptions {
  std::string scenario = "paper";
  std::string path_file;
  bool straight = false;
  bool agl = false;       // --path's z values are heights above the terrain
  bool resample = false;  // --path resampled by arc length to --samples (or the scenario's) N
  std::string svg, html;
  ScenarioOverrides overrides;
  PathExportOptions exports;
  CommonOptions common;
};

// "feasible, Z = 1070.08" or "not feasible": the verdict the summary line and the figure's caption
// begin with.
std::string eval_verdict(const Evaluation& e) {
  if (!e.feasible) return "not feasible";
  char z[64];
  std::snprintf(z, sizeof z, "%.2f", e.total);
  return "feasible, Z = " + std::string(z);
}

// What follows the verdict: the first reason it is not feasible, and the weighted terms.
std::vector<std::string> eval_details(const Evaluation& e) {
  std::vector<std::string> lines;
  if (!e.feasible) lines.push_back("why: " + first_infeasibility(e));
  lines.push_back("terms: " + weighted_terms_text(e));
  return lines;
}

// "eval on 'paper' (100 waypoints): feasible, Z = 1070.08 (length ...)" or why it is not.
std::string eval_summary_line(const std::string& scenario, const std::string& waypoints,
                              const Evaluation& e) {
  std::string line = "eval on '" + scenario + "' (" + waypoints + "): " + eval_verdict(e);
  if (!e.feasible) line += ": " + first_infeasibility(e);
  return line + " (" + weighted_terms_text(e) + ")\n";
}

int run_eval(const EvalOptions& given) {
  EvalOptions o = given;  // a copy, so that the common --plugin joins the scenario overrides
  o.overrides.plugins = o.common.plugins;
  if (o.path_file.empty() == !o.straight) {
    throw InputError("--path", "give exactly one of --path FILE or --straight");
  }
  const auto scenario = load_scenario(o.scenario, o.overrides);
  check_outputs(o.exports, *scenario, o.common, o.svg, o.html);

  if (o.agl && o.straight) throw InputError("--agl", "applies to --path, not to --straight");
  if (o.resample && o.straight) {
    throw InputError("--resample", "applies to --path; --straight has --samples points already");
  }
  // Z4 sums over waypoints, so a path's score depends on how many it has: N is the file's own
  // unless the user asks for the path resampled.
  if (o.overrides.samples != 0 && !o.straight && !o.resample) {
    throw InputError("--samples",
                     "a --path is scored at its own points; add --resample to resample it by arc "
                     "length to N points");
  }
  std::vector<std::string> notes;  // what the path file held but the path does not use
  // GPX and GeoJSON paths are placed with the frame the mission files are written with.
  const std::unique_ptr<GeoFrame> geo =
      scenario->geo.source == GeoSource::none ? nullptr : make_geo_frame(scenario->geo);
  Waypoints path = o.straight ? straight_path(*scenario, scenario->evaluation.samples)
                              : read_path_file(o.path_file, &notes, geo.get());
  if (o.agl) agl_to_absolute(*scenario, path);
  require_endpoints(*scenario, path);
  const std::size_t points_in_file = path.size();
  if (o.resample) path = resample_by_arc_length(path, scenario->evaluation.samples);
  require_check_node_budget(*scenario, path);
  const auto objective = make_objective(scenario, o.overrides);
  const Evaluation evaluation = objective->evaluate(path);
  nlohmann::json report = evaluation_to_json(evaluation);
  report["scenario"] = scenario->name;
  report["waypoints"] = path.size();
  if (o.resample) report["resampled_from"] = points_in_file;
  report["route"] = route_of(*scenario, path);
  report["weights"] = weights_to_json(*objective);
  if (o.exports.wants_mission() && !evaluation.feasible) {
    throw InputError(o.path_file.empty() ? "--straight" : "--path",
                     "the path is not feasible, so no mission file is written: " +
                         first_infeasibility(evaluation));
  }
  std::optional<MissionSummary> mission;
  std::vector<OutputFile> files = path_export_files(o.exports, *scenario, path, &mission);
  if (mission) report["mission"] = mission_summary_json(*mission);
  if (!o.svg.empty()) {
    PlanFigureData figure;
    figure.title = "sprout eval: " + scenario->name;
    figure.path = path;
    // No history, so no convergence panel: the verdict under the title, the details beside.
    figure.caption = eval_verdict(evaluation);
    figure.details = eval_details(evaluation);
    files.push_back({"--svg", o.svg, plan_figure_svg(*scenario, figure)});
  }
  if (!o.html.empty()) {
    SceneData scene;
    scene.title = "sprout eval: " + scenario->name;
    scene.paths.push_back({o.straight ? "straight line" : o.path_file, "path", path, true});
    files.push_back(scene_output(o.html, *objective, scene));
  }
  const std::string text = report.dump(2) + "\n";
  if (o.common.out_is_file()) files.push_back({"--out", o.common.out, text});
  write_files_atomically(files);
  if (o.common.json_on_stdout()) std::cout << text;
  // Notes only now: a refused path gets its one error line and nothing else.
  for (const auto& note : notes) summary_stream(o.common) << "note: " << note << "\n";
  summary_stream(o.common) << eval_summary_line(
      scenario->name,
      std::to_string(path.size()) + " waypoints" +
          (o.resample ? ", resampled from " + std::to_string(points_in_file) : ""),
      evaluation);
  if (mission) summary_stream(o.common) << mission_summary_line(*mission);
  return 0;  // the evaluation ran, feasible or not
}

}  // namespace

Command add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  auto* command =
      app.add_subcommand("eval", "Evaluate a path: exact Z, Z1..Z4, feasibility, safety");
  add_scenario_argument(*command, options->scenario);
  command->add_option(
      "--path", options->path_file,
      "Path file: CSV with columns x,y,z (a header names them in any order), a result JSON "
      "with \"path\", or with the scenario's \"geo\" a GPX track or route or a GeoJSON "
      "LineString (docs/missions.md)");
  command->add_flag("--agl", options->agl,
                    "--path's z values are heights above the terrain, not absolute altitudes");
  command->add_flag("--resample", options->resample,
                    "Resample --path by arc length to --samples (default: the scenario's) "
                    "waypoints before scoring it");
  command->add_flag("--straight", options->straight,
                    "Evaluate the straight start-target line (evaluation.samples waypoints)");
  add_scenario_overrides(*command, options->overrides);
  command->add_option("--svg", options->svg, "Write a figure of the path (SVG)");
  command->add_option("--html", options->html,
                      "Write a 3-D view of the path: one self-contained web page (three.js)");
  add_path_export_options(*command, options->exports);
  add_common_options(*command, options->common,
                     {"Write the JSON report to this file (default, or -: stdout)",
                      "Print the JSON report on stdout (also with --out FILE)"});
  return {command, [options] { return run_eval(*options); }};
}

}  // namespace sprout::cli
