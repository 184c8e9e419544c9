#pragma once
// register_builtin_refiners(): the one place that lists sprout's own refiners.

#include "sprout/pipeline/refiner.hpp"

namespace sprout {

void register_builtin_refiners(RefinerRegistry& registry);
RefinerRegistry builtin_refiner_registry();

}  // namespace sprout
