// `sprout plan [SCENARIO] --seeder NAME ...`: seed candidate paths, refine them, report the best
// and write the files a user asked for (result JSON, CSV, figure, mission files).
#include <cstdio>
#include <iostream>
#include <limits>

#include "commands.hpp"
#include "output.hpp"
#include "path_exports.hpp"
#include "plugin_options.hpp"
#include "scenario_argument.hpp"
#include "scenario_overrides.hpp"
#include "seeder_setup.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/figures/plan_figure.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_json.hpp"

namespace sprout::cli {
namespace {

struct PlanOptions {
  std::string scenario = "paper";
  std::string seeder = "mspgpp";
  std::uint64_t seed = 1;
  std::size_t iterations = 200;
  std::size_t evaluations = 0;
  double time_limit = 0;
  std::size_t candidates = 5;
  std::size_t control_points = 12;
  int degree = 3;
  std::vector<std::string> settings;
  std::string refine = "nlopt";
  double refine_time_limit = 0;
  std::size_t refine_evaluations = 2000;
  std::size_t threads = 0;
  ScenarioOverrides overrides;
  std::string out, svg;
  PathExportOptions exports;
  bool json = false, quiet = false;
};

// --set name=value goes to the seeder, --set refine.name=value to the refiner.
void split_settings(const std::vector<std::string>& settings, OptionValues& seeder,
                    OptionValues* refiner) {
  for (const auto& s : settings) {
    if (s.rfind("refine.", 0) == 0) {
      if (!refiner) throw InputError("--set", "'" + s + "' needs a refiner (--refine is none)");
      refiner->assign(s.substr(7));
    } else {
      seeder.assign(s);
    }
  }
}

void check_ranges(const PlanOptions& o) {
  if (o.iterations < 1 || o.iterations > 10000000) {
    throw InputError("--iterations", "must be between 1 and 10000000");
  }
  if (o.candidates < 1 || o.candidates > 100) {
    throw InputError("--candidates", "must be between 1 and 100");
  }
  if (o.degree < 1 || o.degree > 7) throw InputError("--degree", "must be between 1 and 7");
  if (o.control_points < std::max<std::size_t>(3, static_cast<std::size_t>(o.degree) + 1) ||
      o.control_points > 1000) {
    throw InputError("--control-points", "must be between max(3, degree + 1) and 1000");
  }
  if (!(o.time_limit >= 0) || o.time_limit > 1e6) {
    throw InputError("--time-limit", "must be between 0 (none) and 1e6 seconds");
  }
  if (!(o.refine_time_limit >= 0) || o.refine_time_limit > 1e6) {
    throw InputError("--refine-time-limit", "must be between 0 (none) and 1e6 seconds");
  }
  if (o.threads > kMaxRefineThreads) {
    throw InputError("--threads", "must be between 0 (one per core) and 256");
  }
}

void print_summary(const PlanOptions& o, const Scenario& s, const PlanResult& r,
                   const std::string& refiner) {
  char line[640];
  const std::string method = refiner.empty() ? o.seeder : o.seeder + " + " + refiner;
  if (r.found()) {
    const Candidate& best = r.candidates.front();
    const Evaluation& e = best.evaluation;
    char origin[200];
    if (!r.refinement) {
      std::snprintf(origin, sizeof origin, "found at iteration %zu of %zu", best.iteration,
                    r.seeding.iterations);
    } else {
      std::snprintf(origin, sizeof origin,
                    "best seed Z %.2f; refined from the candidate of iteration %zu of %zu",
                    r.seeding.candidates.front().evaluation.total, best.iteration,
                    r.seeding.iterations);
    }
    // The route names every threat: on a long list the result JSON holds it.
    const std::string route = best.route.empty()        ? "(no threats)"
                              : best.route.size() <= 16 ? best.route
                                                        : "in the result JSON";
    std::snprintf(line, sizeof line,
                  "%s on '%s' (seed %llu): feasible, Z = %.2f (length %.1f m, altitude %.2f, "
                  "threat %.2f, maneuver %.3f); route %s; %s; %zu candidate(s); %.3f s\n",
                  method.c_str(), s.name.c_str(), static_cast<unsigned long long>(o.seed), e.total,
                  e.term("length"), e.term("altitude"), e.term("threat"), e.term("maneuver"),
                  route.c_str(), origin, r.candidates.size(), r.seconds);
  } else {
    std::snprintf(line, sizeof line, "%s on '%s' (seed %llu): %s; %.3f s\n", method.c_str(),
                  s.name.c_str(), static_cast<unsigned long long>(o.seed),
                  r.failure_reason().c_str(), r.seconds);
  }
  std::cerr << line;
  if (r.refine_stage.status != "ok") {
    std::cerr << "refinement " << r.refine_stage.status << ": " << r.refine_stage.message << "\n";
  }
}

void print_mission_summary(const nlohmann::json& m) {
  char line[400];
  const auto clearance = [](const nlohmann::json& v) {
    return v.is_null() ? std::string("n/a") : std::to_string(v.get<double>()).substr(0, 6) + " m";
  };
  std::snprintf(line, sizeof line,
                "mission: %zu of %zu waypoints (within %.3g m, %zu put back for safety); the "
                "thinned legs, checked exactly: %s, threat clearance %s, terrain clearance %s\n",
                m.at("mission_waypoints").get<std::size_t>(), m.at("waypoints").get<std::size_t>(),
                m.at("thin_tolerance_m").get<double>(),
                m.at("restored_for_safety").get<std::size_t>(),
                m.at("feasible").get<bool>() ? "feasible" : "NOT feasible",
                clearance(m.at("min_threat_clearance")).c_str(),
                clearance(m.at("min_terrain_clearance")).c_str());
  std::cerr << line;
}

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
  check_ranges(o);
  const SeederRegistry registry = seeder_registry(o.overrides.plugins, {o.seeder});
  const RefinerRegistry refiners = builtin_refiner_registry();
  OptionValues options = registry.default_options(o.seeder);
  const bool refining = o.refine != "none";
  const std::string refiner = refiner_name(o.refine);
  OptionValues refine_options = refining ? refiners.default_options(refiner) : OptionValues{};
  split_settings(o.settings, options, refining ? &refine_options : nullptr);
  const auto scenario = load_scenario(o.scenario, o.overrides);
  check_outputs(o.exports, *scenario, o.out, o.svg);

  Problem problem{make_objective(scenario, o.overrides), {o.control_points, o.degree}};
  const auto seeder = registry.create(o.seeder, options);
  const auto refine = refining ? refiners.create(refiner, refine_options) : nullptr;
  PlanRequest request;
  request.seeding = {o.seed, {o.iterations, o.evaluations, 0}, o.candidates};
  request.refine_budget = {o.refine_evaluations, 0, o.refine_time_limit};
  request.time_limit = o.time_limit;
  request.threads = o.threads;
  const PlanResult result = plan_path(problem, *seeder, refine.get(), request);

  PlanLabels labels{scenario->name, o.seeder,          refining ? refiner : "none",
                    o.seed,         options.to_json(), refine_options.to_json()};
  nlohmann::json report = plan_result_to_json(result, labels);
  report["weights"] = weights_json(*problem.objective);
  std::vector<OutputFile> files;
  if (result.found()) {
    nlohmann::json mission;
    files = path_export_files(o.exports, *scenario, result.candidates.front().path, &mission);
    if (!mission.is_null()) report["mission"] = mission;
  } else if (!o.exports.requested().empty() && !o.quiet) {
    std::cerr << "no feasible path: the CSV and mission files were not written\n";
  }
  if (!o.svg.empty())
    files.push_back(
        {"--svg", o.svg,
         plan_figure(*scenario, result, refining ? o.seeder + " + " + refiner : o.seeder)});
  const std::string json_text = report.dump(2) + "\n";
  if (!o.out.empty() && o.out != "-") files.push_back({"--out", o.out, json_text});
  write_files_atomically(files);
  // stdout holds the result JSON and nothing else: with --json, or when no --out names a file.
  if (o.json || o.out.empty() || o.out == "-") std::cout << json_text;
  if (!o.quiet) {
    print_summary(o, *scenario, result, refining ? refiner : "");
    if (report.contains("mission")) print_mission_summary(report["mission"]);
  }
  return result.found() ? 0 : 1;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  auto* command =
      app.add_subcommand("plan", "Plan a path: seed candidates, refine, report the best");
  add_scenario_argument(*command, o->scenario);
  command->add_option("--seeder", o->seeder, "Seeder: mspgpp, pgpp, pso, gwo, rrt (sprout list)")
      ->capture_default_str();
  command->add_option("--seed", o->seed, "Random seed; the same seed gives the same result")
      ->capture_default_str();
  command->add_option("--iterations", o->iterations, "Iterations (MaxIt; paper: 200)")
      ->capture_default_str();
  command->add_option("--evaluations", o->evaluations, "Budget of exact evaluations (0: none)")
      ->capture_default_str();
  command
      ->add_option("--time-limit", o->time_limit,
                   "Wall-time limit of the whole plan, seconds (0: none); with refinement the "
                   "seeder gets half, the refiner the rest")
      ->capture_default_str();
  command->add_option("--candidates", o->candidates, "Distinct candidates kept (k)")
      ->capture_default_str();
  command->add_option("--control-points", o->control_points, "B-spline control points per path")
      ->capture_default_str();
  command->add_option("--degree", o->degree, "B-spline degree")->capture_default_str();
  command->add_option("--set", o->settings,
                      "Seeder option name=value, refiner option refine.name=value (repeatable)");
  command
      ->add_option("--refine", o->refine,
                   "Refiner: none, nlopt (SLSQP), nlopt:LD_MMA, ..., ipopt (sprout list)")
      ->capture_default_str();
  command
      ->add_option("--refine-time-limit", o->refine_time_limit,
                   "Wall time per refined candidate, seconds (0: none)")
      ->capture_default_str();
  command
      ->add_option("--refine-evaluations", o->refine_evaluations,
                   "Evaluations per refined candidate")
      ->capture_default_str();
  command
      ->add_option("--threads", o->threads,
                   "Threads of the seeding and candidates refined at once (0: one per core); the "
                   "result is the same")
      ->capture_default_str();
  add_scenario_overrides(*command, o->overrides);
  command->add_option("--out", o->out, "Write the result JSON to this file (default stdout)");
  command->add_option("--svg", o->svg, "Write a figure of the plan (SVG)");
  add_path_export_options(*command, o->exports);
  command->add_flag("--json", o->json, "Print the result JSON on stdout (also with --out)");
  command->add_flag("--quiet,-q", o->quiet, "No summary on stderr (errors are still printed)");
  return {command, [o] { return run_plan(*o); }};
}

}  // namespace sprout::cli
