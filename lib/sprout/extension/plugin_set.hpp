#pragma once
// Loading plugins (plugin.hpp) and handing what they register to objectives and seeder
// registries. The command line's --plugin, the Python module's load_plugin and users' programs
// all load through this class.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sprout/objective/objective.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout {

struct PluginTerm {
  std::shared_ptr<const CostTerm> term;
  double weight;
  std::string plugin;  // the name of the plugin that registered it
};

struct PluginSeeder {
  SeederInfo info;
  std::string plugin;
};

struct LoadedPlugin {
  std::string file;  // as given
  std::string name;  // the entry's name
  std::vector<std::string> terms, seeders;
};

class PluginSet {
 public:
  // dlopens the file, checks its entry (plugin.hpp) and runs its registration. Throws
  // InputError("plugin", ...) naming the file and the reason: no such file, not a loadable
  // shared library, no sprout_plugin_entry, built for another sprout version, a name already
  // taken (by a built-in or another plugin), or registration threw. A file this set has loaded
  // already is skipped. A library once loaded stays loaded until the process ends: the terms and
  // seeders it made live on in objectives and registries.
  void load(const std::filesystem::path& file);

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
  const std::vector<PluginTerm>& terms() const { return terms_; }
  const std::vector<PluginSeeder>& seeders() const { return seeders_; }
  bool empty() const { return plugins_.empty(); }

  // The plugins a scenario names (Scenario::plugins), loaded as load() does.
  void load_for(const Scenario& scenario);

  // Adds every plugin term with its weight (the scenario's, when its weights name the term), then
  // checks that every weight the scenario names has its term (require_known_weights). Throws
  // InputError("plugin", ...) when the objective has a term of that name already.
  void add_terms_to(Objective& objective) const;
  // Adds every plugin seeder. Throws InputError("plugin", ...) on a name already registered.
  void add_seeders_to(SeederRegistry& registry) const;

 private:
  std::vector<void*> handles_;  // dlopen handles, never closed (see load)
  std::vector<LoadedPlugin> plugins_;
  std::vector<PluginTerm> terms_;
  std::vector<PluginSeeder> seeders_;
};

}  // namespace sprout
