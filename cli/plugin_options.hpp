#pragma once
// --plugin FILE (repeatable), one of the common options (common_options.hpp): shared libraries
// that add cost terms and seeders (sprout/extension/plugin.hpp). Each command builds its seeder
// registry and objective through these helpers, so that a plugin's terms and seeders appear
// wherever the built-in ones do.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "sprout/extension/plugin_set.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::cli {

void add_plugin_option(CLI::App& command, std::vector<std::string>& files);

// The process's plugins with these files loaded (each file once, however often it is asked
// for). Throws InputError("--plugin", ...) for a file that cannot be loaded.
const PluginSet& load_plugins(const std::vector<std::string>& files);
// The plugins the scenario names ("plugins", relative to its file), into the same set.
void load_scenario_plugins(const Scenario& scenario);

// The built-in seeders, pagmo's, then those of the plugins (sprout/plugins/offered_seeders.hpp,
// with these plugin files loaded). pagmo's are left out (and pagmo is not loaded) when every one
// of `named`, the seeders the command will use, is built in; an unknown name still gets them, for
// the message's suggestions. all_seeders: pagmo's always.
SeederRegistry seeder_registry(const std::vector<std::string>& plugins,
                               const std::vector<std::string>& named);
SeederRegistry all_seeders(const std::vector<std::string>& plugins);

// The scenario's objective (Z1..Z4 with its weights) plus the cost terms of the plugins, those
// given and those the scenario names, with the scenario's weights for them.
std::shared_ptr<Objective> objective_with_plugins(std::shared_ptr<const Scenario> scenario,
                                                  const std::vector<std::string>& plugins);

}  // namespace sprout::cli
