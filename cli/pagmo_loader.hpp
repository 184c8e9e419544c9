#pragma once
// sprout::pagmo for the command line, loaded on first use: only `sprout list`, `sprout pareto`
// and a seeder that is not built in (pagmo:*) map pagmo, TBB and Boost.Serialization, which take
// 27 ms of every start-up. Only with SPROUT_HAVE_PAGMO.
#include "sprout/pagmo/pagmo_operations.hpp"

namespace sprout::cli {

// Loads libsprout_pagmo on the first call (thread-safe; a static build has it linked in).
// Throws std::runtime_error naming the file when it cannot be loaded
// (sprout/base/module_loader.hpp).
const pagmo_plugin::PagmoOperations& pagmo_operations();

}  // namespace sprout::cli
