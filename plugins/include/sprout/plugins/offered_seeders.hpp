#pragma once
// The seeders a front end offers, one set-up for the command line and the Python module: sprout's
// own, pagmo's where this build has them (sprout/extension/pagmo_module.hpp), then the plugins'.
#include <string>
#include <vector>

#include "sprout/extension/plugin_set.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout {

// Every seeder on offer; pagmo's module is loaded (on first use) when this build has it.
SeederRegistry offered_seeders(const PluginSet& plugins);

// The seeders on offer for a run that uses `named`. pagmo's are left out (and pagmo, which takes
// 27 ms to load, is not loaded) when every name is built in; an unknown name still gets them, for
// the message's suggestions. Throws InputError("seeder", ...) for a pagmo:* name when this build
// has no pagmo, saying so, rather than "no seeder named".
SeederRegistry offered_seeders(const PluginSet& plugins, const std::vector<std::string>& named);

// The seeders `sprout bench` runs when it is not given --seeders: sprout's own
// (builtin_seeders.hpp: mspgpp, pgpp, pso, gwo, rrt), then every seeder the loaded plugins
// register, in their order: a plugin loaded into a bench is there to be compared. pagmo's join
// only by name (twelve algorithms, and 27 ms to load pagmo).
std::vector<std::string> default_bench_seeders(const PluginSet& plugins);

}  // namespace sprout
