// `sprout validate SCENARIO`: check a scenario and summarise what sprout derived from it.
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "common_options.hpp"
#include "endpoint_options.hpp"
#include "output.hpp"
#include "plugin_options.hpp"
#include "scenario_argument.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/report/plan_report.hpp"

namespace sprout::cli {
namespace {

struct ValidateOptions {
  std::string scenario = "paper";
  EndpointOptions endpoints;
  CommonOptions common;  // --plugin FILE: besides the scenario's own "plugins"
};

void print_summary(const Scenario& s) {
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "scenario '" << s.name << "' is valid\n";
  std::cout << "  bounds   x [" << s.bounds.min.x() << ", " << s.bounds.max.x() << "]  y ["
            << s.bounds.min.y() << ", " << s.bounds.max.y() << "]  z [" << s.bounds.min.z() << ", "
            << s.bounds.max.z() << "]\n";
  std::cout << "  start    (" << s.start.x() << ", " << s.start.y() << ", " << s.start.z()
            << ")  target (" << s.target.x() << ", " << s.target.y() << ", " << s.target.z()
            << ")\n";
  if (s.terrain) {
    std::cout << "  terrain  " << s.terrain->cols() << " x " << s.terrain->rows() << " nodes, cell "
              << s.terrain->cell_size() << " m, heights " << s.terrain->min_height() << " .. "
              << s.terrain->max_height() << " m\n";
  } else {
    std::cout << "  terrain  none\n";
  }
  std::cout << "  threats  " << s.zones.size()
            << " (R_o obstacle, r expansion eq.18, R_hard collision, L danger eq.19)\n";
  for (std::size_t i = 0; i < s.zones.size(); ++i) {
    const auto& z = s.zones[i];
    std::cout << "    [" << i << "] " << (z.shape == ThreatShape::sphere ? "sphere  " : "cylinder")
              << " R_o " << z.obstacle_radius << "  r " << z.radii.expansion << "  R_hard "
              << z.radii.hard << "  L " << z.radii.danger << "\n";
  }
}

nlohmann::json summary_json(const Scenario& s) {
  nlohmann::json j = {{"valid", true}, {"scenario", scenario_to_json(s)}};
  nlohmann::json zones = nlohmann::json::array();
  for (const auto& z : s.zones) {
    zones.push_back({{"obstacle_radius", z.obstacle_radius},
                     {"expansion", z.radii.expansion},
                     {"sphere_radius", z.radii.sphere},
                     {"hard_radius", z.radii.hard},
                     {"danger_radius", z.radii.danger}});
  }
  j["threat_radii"] = zones;
  if (s.terrain) {
    j["terrain"] = {{"rows", s.terrain->rows()},
                    {"cols", s.terrain->cols()},
                    {"cell_size", s.terrain->cell_size()},
                    {"min_height", s.terrain->min_height()},
                    {"max_height", s.terrain->max_height()}};
  }
  return j;
}

int run_validate(const ValidateOptions& o) {
  if (o.common.out_is_file()) check_output_paths({{"--out", o.common.out, ""}});
  const auto s = std::make_shared<const Scenario>(scenario_with_endpoints(o.scenario, o.endpoints));
  // The objective as plan would build it: the plugins load, every weight the scenario names has
  // its term, and every term fits the scenario's evaluation.samples.
  const auto objective = objective_with_plugins(s, o.common.plugins);
  require_defined_waypoints(*objective);
  nlohmann::json j = summary_json(*s);
  j["weights"] = weights_to_json(*objective);
  if (o.common.out_is_file()) {
    write_file_atomically(o.common.out, j.dump(2) + "\n");
    summary_stream(o.common) << "scenario '" << s->name << "' is valid; wrote " << o.common.out
                             << "\n";
  }
  // stdout: the JSON with --json or --out -, the text summary when no --out is given.
  if (o.common.json || o.common.out == "-") {
    emit_json(j, "");
  } else if (o.common.out.empty()) {
    print_summary(*s);
    std::cout << "  weights ";
    const char* separator = " ";
    for (const auto& t : objective->terms()) {
      std::cout << separator << t.term->name() << " " << std::defaultfloat << t.weight;
      separator = ", ";
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  auto* command =
      app.add_subcommand("validate", "Check a scenario; print its derived threat radii");
  add_scenario_argument(*command, options->scenario);
  add_endpoint_options(*command, options->endpoints);
  add_common_options(*command, options->common,
                     {"Write the summary JSON to this file (-: stdout)",
                      "Print the summary as JSON on stdout (also with --out FILE)"});
  return {command, [options] { return run_validate(*options); }};
}

}  // namespace sprout::cli
