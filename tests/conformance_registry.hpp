#pragma once
// The seeders the conformance suite runs: every built-in one and, when sprout is built with
// pagmo2, every pagmo:* seeder too (they must pass the same battery), as every front end offers
// them (sprout/extension/pagmo_module.hpp).
#include "sprout/extension/pagmo_module.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

namespace sprout::test {

inline SeederRegistry conformance_registry() {
  SeederRegistry registry = builtin_seeder_registry();
  add_pagmo_seeders(registry);
  return registry;
}

}  // namespace sprout::test
