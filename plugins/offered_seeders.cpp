#include "sprout/plugins/offered_seeders.hpp"

#include <algorithm>

#include "sprout/base/input_error.hpp"
#include "sprout/extension/pagmo_module.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

namespace sprout {
namespace {

SeederRegistry seeders_with(const PluginSet& plugins, bool pagmo) {
  SeederRegistry registry = builtin_seeder_registry();
  if (pagmo) add_pagmo_seeders(registry);
  plugins.add_seeders_to(registry);
  return registry;
}

}  // namespace

SeederRegistry offered_seeders(const PluginSet& plugins) {
  return seeders_with(plugins, true);
}

SeederRegistry offered_seeders(const PluginSet& plugins, const std::vector<std::string>& named) {
  if (!pagmo_seeders_available()) {
    for (const auto& name : named) {
      if (name.rfind("pagmo:", 0) == 0) {
        throw InputError("seeder", "'" + name +
                                       "' needs sprout built with pagmo2 (Debian: libpagmo-dev); "
                                       "this build has no pagmo:* seeders");
      }
    }
  }
  const std::vector<std::string> builtin = builtin_seeder_registry().names();
  const bool all_builtin = std::all_of(named.begin(), named.end(), [&](const std::string& name) {
    return std::find(builtin.begin(), builtin.end(), name) != builtin.end();
  });
  return seeders_with(plugins, !all_builtin);
}

std::vector<std::string> default_bench_seeders(const PluginSet& plugins) {
  return seeders_with(plugins, false).names();
}

}  // namespace sprout
