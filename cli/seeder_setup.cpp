#include "seeder_setup.hpp"

#include "builtin_seeders.hpp"
#ifdef SPROUT_HAVE_PAGMO
#include "pagmo/pagmo_seeders.hpp"
#endif

namespace sprout::cli {

SeederRegistry cli_seeder_registry() {
  SeederRegistry registry = builtin_seeder_registry();
#ifdef SPROUT_HAVE_PAGMO
  pagmo_plugin::register_pagmo_seeders(registry);
#endif
  return registry;
}

}  // namespace sprout::cli
