#pragma once
// sprout::pagmo's Pareto fronts for `sprout pareto`, loaded on first use, since pagmo, TBB and
// Boost.Serialization take 27 ms of every start-up. (Its seeders come through the library:
// sprout/extension/pagmo_module.hpp.) Only with SPROUT_HAVE_PAGMO.
#include "sprout/pagmo/pagmo_operations.hpp"

namespace sprout::cli {

// Loads libsprout_pagmo on the first call (thread-safe; a static build has it linked in).
// Throws std::runtime_error naming the file when it cannot be loaded
// (sprout/base/module_loader.hpp).
const pagmo_adapter::PagmoOperations& pagmo_operations();

}  // namespace sprout::cli
