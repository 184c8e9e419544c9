#pragma once
// The seeders the conformance suite runs: every built-in one and, when sprout is built with
// pagmo2, every pagmo:* seeder too (they must pass the same battery).
#include "sprout/plugins/builtin_seeders.hpp"
#ifdef SPROUT_HAVE_PAGMO
#include "sprout/pagmo/pagmo_seeders.hpp"
#endif

namespace sprout::test {

inline SeederRegistry conformance_registry() {
  SeederRegistry registry = builtin_seeder_registry();
#ifdef SPROUT_HAVE_PAGMO
  pagmo_plugin::register_pagmo_seeders(registry);
#endif
  return registry;
}

}  // namespace sprout::test
