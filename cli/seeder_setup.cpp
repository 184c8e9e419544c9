#include "seeder_setup.hpp"

#include "sprout/plugins/builtin_seeders.hpp"
#ifdef SPROUT_HAVE_PAGMO
#include "pagmo_loader.hpp"
#endif

namespace sprout::cli {

SeederRegistry cli_seeder_registry([[maybe_unused]] bool with_pagmo) {
  SeederRegistry registry = builtin_seeder_registry();
#ifdef SPROUT_HAVE_PAGMO
  if (with_pagmo) pagmo_operations().register_pagmo_seeders(registry);
#endif
  return registry;
}

}  // namespace sprout::cli
