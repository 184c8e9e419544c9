#pragma once
// register_builtin_refiners(): the one place that lists sprout's own refiners.
#include <string>

#include "sprout/pipeline/refiner.hpp"

namespace sprout {

void register_builtin_refiners(RefinerRegistry& registry);
RefinerRegistry builtin_refiner_registry();

// The registry name a user's refiner name stands for: "nlopt" alone is NLopt's SLSQP, the default
// refiner; every other name is itself.
std::string refiner_name(const std::string& name);

}  // namespace sprout
