// `sprout eval SCENARIO --path FILE`: the exact cost and safety report of a given path.
#include <iostream>

#include "commands.hpp"
#include "output.hpp"
#include "scenario_argument.hpp"
#include "sprout/evaluation_json.hpp"
#include "sprout/input_error.hpp"
#include "sprout/objective.hpp"
#include "sprout/path_io.hpp"
#include "sprout/scenario_io.hpp"

namespace sprout::cli {
namespace {

struct EvalOptions {
  std::string scenario = "paper";
  std::string path_file;
  bool straight = false;
  std::string out;
};

int run_eval(const EvalOptions& o) {
  if (o.path_file.empty() == !o.straight) {
    throw InputError("--path", "give exactly one of --path FILE or --straight");
  }
  auto scenario = std::make_shared<const Scenario>(resolve_scenario(o.scenario));
  Waypoints path = o.straight ? straight_path(*scenario, scenario->evaluation.samples)
                              : read_path_file(o.path_file);
  require_endpoints(*scenario, path);
  require_check_node_budget(*scenario, path);
  const Objective objective(scenario);
  nlohmann::json report = evaluation_to_json(objective.evaluate(path));
  report["scenario"] = scenario->name;
  report["waypoints"] = path.size();
  emit_json(report, o.out);
  return 0;  // the evaluation ran, feasible or not
}

}  // namespace

Command add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  auto* command =
      app.add_subcommand("eval", "Evaluate a path: exact Z, Z1..Z4, feasibility, safety");
  add_scenario_argument(*command, options->scenario);
  command->add_option("--path", options->path_file,
                      "Path file: CSV x,y,z (header optional) or a result JSON with \"path\"");
  command->add_flag("--straight", options->straight,
                    "Evaluate the straight start-target line (evaluation.samples waypoints)");
  command->add_option("--out", options->out, "Write the JSON report to this file (default stdout)");
  return {command, [options] { return run_eval(*options); }};
}

}  // namespace sprout::cli
