#pragma once
// pagmo's seeders (pagmo:cmaes, pagmo:de, ...) for every front end, from sprout's pagmo module
// (plugins/pagmo, optional: built when pagmo2 is found). A shared build loads the module on first
// use (sprout/base/module_loader.hpp), because pagmo, TBB and Boost.Serialization take 27 ms of
// every start-up; a static build has them when the program links the module.
#include "sprout/pipeline/seeder_registry.hpp"

// The module's entry point that adds its seeders, looked up by this name. The module defines it
// (plugins/pagmo/pagmo_operations.cpp); the library only calls it.
#define SPROUT_PAGMO_SEEDERS_SYMBOL "sprout_pagmo_add_seeders"
extern "C" void sprout_pagmo_add_seeders(sprout::SeederRegistry& registry);

namespace sprout {

// Whether this build offers pagmo's seeders: the module was built (shared) or linked (static).
bool pagmo_seeders_available();

// Adds pagmo's seeders to the registry when available, loading the module on the first call;
// nothing otherwise. Throws std::runtime_error naming the file when the module cannot be loaded.
void add_pagmo_seeders(SeederRegistry& registry);

}  // namespace sprout
