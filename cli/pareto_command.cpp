// `sprout pareto [SCENARIO] --algorithm nsga2|moead --population P --generations G --out DIR`:
// the Pareto front of (length, altitude, threat, maneuver) over feasible paths, by pagmo2's
// NSGA-II or MOEA/D (docs/pagmo.md). Needs sprout built with pagmo2 (SPROUT_HAVE_PAGMO).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "common_options.hpp"
#include "endpoint_options.hpp"
#include "finite_number.hpp"
#include "library_words.hpp"
#include "output.hpp"
#include "run_watch.hpp"
#include "scenario_argument.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#ifdef SPROUT_HAVE_PAGMO
#include "pagmo_loader.hpp"
#endif

namespace sprout::cli {
namespace {

struct ParetoOptions {
  std::string scenario = "paper";
  std::string algorithm = "nsga2";
  std::size_t population = 64;
  std::size_t generations = 100;
  std::uint64_t seed = 1;
  std::size_t control_points = 12;
  int degree = 3;
  std::string weights;
  bool uniform_init = false;
  EndpointOptions endpoints;
  CommonOptions common;  // --out DIR: a folder, required
};

#ifdef SPROUT_HAVE_PAGMO

void check_options(const ParetoOptions& o) {
  const std::string& out = o.common.out;
  if (out.empty()) throw InputError("--out", "a folder for the front's files is required");
  if (out == "-") {
    throw InputError("--out",
                     "names the front's folder of files; for front.json on stdout use --json");
  }
  // The front is of the four built-in terms: a plugin's term would be a fifth objective.
  if (!o.common.plugins.empty()) {
    throw InputError("--plugin",
                     "pareto's front is of length, altitude, threat and maneuver; plugins' cost "
                     "terms and seeders are not used by it");
  }
  in_cli_words([&] { validate_spline(o.control_points, o.degree); });
  // The folder is made only once the front exists; refuse now what could not be written then.
  namespace fs = std::filesystem;
  fs::path dir = fs::absolute(out);
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    throw InputError("--out", "'" + out + "' exists and is not a folder");
  }
  while (!fs::exists(dir)) dir = dir.parent_path();
  if (!fs::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0) {
    throw InputError("--out", "cannot create or write in '" + out + "'");
  }
}

// "1,1,1,1": one finite weight >= 0 per objective, not all zero; empty: the scenario's.
std::vector<double> parse_weights(const std::string& text, const std::vector<double>& scenario) {
  if (text.empty()) return scenario;
  std::vector<double> w;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const double v = parse_finite_number(item, "--weights");
    if (v < 0) throw InputError("--weights", "'" + item + "' is not a finite number >= 0");
    w.push_back(v);
  }
  if (w.size() != scenario.size()) {
    throw InputError("--weights", "needs " + std::to_string(scenario.size()) +
                                      " comma-separated weights (length, altitude, threat, "
                                      "maneuver), got " +
                                      std::to_string(w.size()));
  }
  bool any = false;
  for (double v : w) any = any || v > 0;
  if (!any) throw InputError("--weights", "at least one weight must be > 0");
  return w;
}

int run_pareto(const ParetoOptions& o) {
  check_options(o);
  const std::string& out = o.common.out;
  const pagmo_adapter::PagmoOperations& pagmo = pagmo_operations();
  pagmo_adapter::ParetoRequest request{o.algorithm, o.population, o.generations, o.seed,
                                       o.uniform_init};
  pagmo.check_pareto_request(request);
  auto scenario =
      std::make_shared<const Scenario>(scenario_with_endpoints(o.scenario, o.endpoints));
  const Problem problem{std::make_shared<const Objective>(scenario), {o.control_points, o.degree}};
  std::vector<double> scenario_weights;
  for (const auto& t : problem.objective->terms()) scenario_weights.push_back(t.weight);
  const std::vector<double> weights = parse_weights(o.weights, scenario_weights);

  // The run on a watched thread: a progress line, and Ctrl-C or SIGTERM ends it after the
  // current generation with the front of the population reached (docs/cli.md).
  RunWatch watch(o.common);
  pagmo_adapter::ParetoResult result;
  watch.run([&] { result = pagmo.pareto_front(problem, request, &watch.control()); });

  // Every file is rendered before the first is written; each is written whole or not at all.
  nlohmann::json doc = pagmo.pareto_json(result, weights);
  doc["scenario"] = scenario->name;
  doc["algorithm"] = o.algorithm;
  doc["seed"] = o.seed;
  doc["generations"] = o.generations;
  doc["generations_run"] = result.generations;
  doc["interrupted"] = result.interrupted;
  doc["status"] = result.front.empty() ? "no feasible member" : "front";
  std::vector<std::pair<std::string, std::string>> files = {
      {"front.json", doc.dump(1) + "\n"},
      {"front.csv", pagmo.pareto_members_csv(result, weights)},
      {"front-paths.csv", pagmo.pareto_paths_csv(result)},
  };
  if (!result.front.empty()) {
    const std::string title = o.algorithm + " front on '" + scenario->name + "' (" +
                              std::to_string(result.front.size()) + " members)";
    files.emplace_back("pareto.svg", pagmo.pareto_scatter_svg(result, weights, title));
    files.emplace_back("front-top-view.svg", pagmo.pareto_top_view_svg(result, weights, *scenario));
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError("--out", "cannot create folder '" + out + "': " + ec.message());
  for (const auto& [name, text] : files) {
    write_file_atomically((std::filesystem::path(out) / name).string(), text);
  }
  if (o.common.json) std::cout << files.front().second;  // front.json

  char line[512];
  if (result.front.empty()) {
    std::snprintf(line, sizeof line,
                  "%s on '%s' (seed %llu): no feasible member in the final population of %zu; "
                  "%zu evaluations, %.2f s; wrote front.json and the CSVs to %s\n",
                  o.algorithm.c_str(), scenario->name.c_str(),
                  static_cast<unsigned long long>(o.seed), result.population, result.evaluations,
                  result.seconds, out.c_str());
  } else {
    const auto& best = result.front[pagmo.weighted_optimum(result, weights)];
    double weighted = 0;
    std::ostringstream b;
    for (std::size_t k = 0; k < weights.size(); ++k) {
      weighted += weights[k] * best.objectives[k];
      b << (k ? "," : "") << weights[k];
    }
    std::snprintf(
        line, sizeof line,
        "%s on '%s' (seed %llu): %zu front members (%zu of %zu feasible); weighted-sum "
        "optimum for b = %s: %.2f (length %.1f m, altitude %.2f, threat %.2f, maneuver "
        "%.3f; Z = %.2f); %zu evaluations, %.2f s; wrote %zu files to %s\n",
        o.algorithm.c_str(), scenario->name.c_str(), static_cast<unsigned long long>(o.seed),
        result.front.size(), result.feasible_in_population, result.population, b.str().c_str(),
        weighted, best.objectives[0], best.objectives[1], best.objectives[2], best.objectives[3],
        best.evaluation.total, result.evaluations, result.seconds, files.size(), out.c_str());
  }
  const std::string cut_short = result.interrupted ? "interrupted after generation " +
                                                         std::to_string(result.generations) + ": "
                                                   : "";
  summary_stream(o.common) << cut_short << line;
  return watch.exit_code(result.front.empty() ? 1 : 0);
}

#else

int run_pareto(const ParetoOptions&) {
  throw InputError("pareto",
                   "this sprout was built without pagmo2 (Debian: libpagmo-dev); "
                   "install it and rebuild");
}

#endif

}  // namespace

Command add_pareto_command(CLI::App& app) {
  auto o = std::make_shared<ParetoOptions>();
  auto* command = app.add_subcommand(
      "pareto",
      "Pareto front of length, altitude, threat and maneuver over feasible paths "
      "(pagmo2's NSGA-II or MOEA/D): CSV, JSON and SVG figures");
  add_scenario_argument(*command, o->scenario);
  add_endpoint_options(*command, o->endpoints);
  command->add_option("--algorithm", o->algorithm, "nsga2 or moead")->capture_default_str();
  command
      ->add_option("--population", o->population,
                   "Individuals (at least 8; NSGA-II: a multiple of 4)")
      ->capture_default_str();
  command->add_option("--generations", o->generations, "Generations; each evaluates a population")
      ->capture_default_str();
  command->add_option("--seed", o->seed, "Random seed; the same seed gives the same front")
      ->capture_default_str();
  command->add_option("--control-points", o->control_points, "B-spline control points per path")
      ->capture_default_str();
  command->add_option("--degree", o->degree, "B-spline degree")->capture_default_str();
  command->add_option("--weights", o->weights,
                      "b1,b2,b3,b4 that mark the weighted-sum optimum (default: the scenario's)");
  command->add_flag("--uniform-init", o->uniform_init,
                    "Start from pagmo's uniform draw instead of sprout's smooth detours");
  add_common_options(*command, o->common,
                     {"Folder for front.json, front.csv, front-paths.csv, pareto.svg and "
                      "front-top-view.svg (required)",
                      "Print front.json on stdout too"});
  return {command, [o] { return run_pareto(*o); }};
}

}  // namespace sprout::cli
