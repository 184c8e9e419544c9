#include "scenario_overrides.hpp"

#include <cmath>
#include <sstream>

#include "finite_number.hpp"
#include "library_words.hpp"
#include "plugin_options.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"

namespace sprout::cli {
namespace {

double parse_weight(const std::string& text, const std::string& option) {
  const double value = parse_finite_number(text, option);
  if (value < 0) throw InputError(option, "weights must be >= 0, got " + text);
  return value;
}

}  // namespace

void add_scenario_overrides(CLI::App& command, ScenarioOverrides& o) {
  command.add_option("--weights", o.weights,
                     "b1,b2,b3,b4: weights of length, altitude, threat, maneuver (eq. 12)");
  command.add_option("--weight", o.weight,
                     "name=value: the weight of one cost term, e.g. threat=2 (repeatable)");
  command.add_option("--samples", o.samples, "Waypoints N of a path (default: the scenario's)");
  add_endpoint_options(command, o.endpoints);
}

std::shared_ptr<const Scenario> load_scenario(const std::string& file_or_name,
                                              const ScenarioOverrides& o) {
  Scenario s = resolve_scenario(file_or_name);
  if (o.samples != 0) in_cli_words([&] { override_samples(s, o.samples); });
  apply_endpoint_options(s, o.endpoints);
  return std::make_shared<const Scenario>(std::move(s));
}

std::shared_ptr<Objective> make_objective(std::shared_ptr<const Scenario> scenario,
                                          const ScenarioOverrides& o) {
  auto objective = objective_with_plugins(std::move(scenario), o.plugins);
  if (!o.weights.empty()) {
    std::vector<std::string> parts;
    std::stringstream text(o.weights);
    for (std::string part; std::getline(text, part, ',');) parts.push_back(part);
    const char* names[] = {"length", "altitude", "threat", "maneuver"};
    if (parts.size() != 4 || o.weights.back() == ',') {
      throw InputError("--weights",
                       "needs 4 comma-separated numbers b1,b2,b3,b4 (length, "
                       "altitude, threat, maneuver), got '" +
                           o.weights + "'");
    }
    for (int i = 0; i < 4; ++i)
      objective->set_weight(names[i], parse_weight(parts[i], "--weights"));
  }
  for (const auto& assignment : o.weight) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("--weight", "expects name=value, got '" + assignment + "'");
    }
    const std::string name = assignment.substr(0, eq);
    const double value = parse_weight(assignment.substr(eq + 1), "--weight");
    try {
      objective->set_weight(name, value);
    } catch (const InputError& e) {
      throw InputError("--weight", "'" + name + "': " + e.problem());
    }
  }
  return objective;
}

}  // namespace sprout::cli
