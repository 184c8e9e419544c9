#include "plugin_options.hpp"

#include "sprout/plugins/offered_seeders.hpp"

namespace sprout::cli {

void add_plugin_option(CLI::App& command, std::vector<std::string>& files) {
  command.add_option("--plugin", files,
                     "Load a plugin (shared library) that adds cost terms or seeders (repeatable)");
}

namespace {

// One set per process: a command that needs the plugins twice (its registry and its objective)
// loads and registers them once.
PluginSet& process_plugins() {
  static PluginSet plugins;
  return plugins;
}

}  // namespace

const PluginSet& load_plugins(const std::vector<std::string>& files) {
  for (const auto& file : files) process_plugins().load(file);
  return process_plugins();
}

void load_scenario_plugins(const Scenario& scenario) {
  process_plugins().load_for(scenario);
}

// The library's one set-up of the seeders on offer, as the Python module gets them.
SeederRegistry seeder_registry(const std::vector<std::string>& plugins,
                               const std::vector<std::string>& named) {
  return offered_seeders(load_plugins(plugins), named);
}

SeederRegistry all_seeders(const std::vector<std::string>& plugins) {
  return offered_seeders(load_plugins(plugins));
}

std::shared_ptr<Objective> objective_with_plugins(std::shared_ptr<const Scenario> scenario,
                                                  const std::vector<std::string>& plugins) {
  load_plugins(plugins);
  load_scenario_plugins(*scenario);
  auto objective = std::make_shared<Objective>(std::move(scenario));
  process_plugins().add_terms_to(*objective);
  return objective;
}

}  // namespace sprout::cli
