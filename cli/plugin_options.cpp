#include "plugin_options.hpp"

#include <algorithm>

#include "sprout/extension/pagmo_module.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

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

namespace {

SeederRegistry registry_with(bool pagmo, const std::vector<std::string>& plugins) {
  SeederRegistry registry = builtin_seeder_registry();
  // pagmo's module costs start-up time that a command using sprout's own seeders need not pay.
  if (pagmo) add_pagmo_seeders(registry);
  load_plugins(plugins).add_seeders_to(registry);
  return registry;
}

}  // namespace

SeederRegistry seeder_registry(const std::vector<std::string>& plugins,
                               const std::vector<std::string>& named) {
  const std::vector<std::string> builtin = builtin_seeder_registry().names();
  const bool all_builtin = std::all_of(named.begin(), named.end(), [&](const std::string& name) {
    return std::find(builtin.begin(), builtin.end(), name) != builtin.end();
  });
  return registry_with(!all_builtin, plugins);
}

SeederRegistry all_seeders(const std::vector<std::string>& plugins) {
  return registry_with(true, plugins);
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
