#pragma once
// The seeders the command line offers: sprout's own, and pagmo's (`pagmo:*`) when sprout is built
// with pagmo2 (SPROUT_HAVE_PAGMO).
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::cli {

// with_pagmo: pagmo's too, loading sprout::pagmo (pagmo_loader.hpp), which costs start-up time
// that a command using sprout's own seeders need not pay.
SeederRegistry cli_seeder_registry(bool with_pagmo);

}  // namespace sprout::cli
