#pragma once
// register_pagmo_seeders(): pagmo2's algorithms as sprout seeders, "pagmo:cmaes", "pagmo:de", ...
// (algorithm_catalogue.hpp). Includes no pagmo header, so the command line can call it.
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::pagmo_adapter {

void register_pagmo_seeders(SeederRegistry& registry);

}  // namespace sprout::pagmo_adapter
