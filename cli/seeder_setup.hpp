#pragma once
// The seeders the command line offers: sprout's own, and pagmo's (`pagmo:*`) when sprout is built
// with pagmo2 (SPROUT_HAVE_PAGMO).
#include "sprout/seeder_registry.hpp"

namespace sprout::cli {

SeederRegistry cli_seeder_registry();

}  // namespace sprout::cli
