#pragma once
// register_builtin_seeders(): the one place that lists sprout's own seeders.
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout {

void register_builtin_seeders(SeederRegistry& registry);
// A registry holding exactly the built-in seeders.
SeederRegistry builtin_seeder_registry();

}  // namespace sprout
