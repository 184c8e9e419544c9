// offered_seeders (sprout/plugins/offered_seeders.hpp): the one set-up of the seeders the command
// line and the Python module offer.
#include <doctest/doctest.h>

#include <algorithm>

#include "sprout/base/input_error.hpp"
#include "sprout/extension/pagmo_module.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/plugins/offered_seeders.hpp"
#include "test_support.hpp"

namespace {

bool has_pagmo_seeder(const sprout::SeederRegistry& registry) {
  const auto names = registry.names();
  return std::any_of(names.begin(), names.end(),
                     [](const std::string& n) { return n.rfind("pagmo:", 0) == 0; });
}

}  // namespace

TEST_CASE("offered seeders: sprout's own, and pagmo's where built, only when a run needs them") {
  const sprout::PluginSet none;
  CHECK(sprout::offered_seeders(none, {"mspgpp", "pso"}).names() ==
        sprout::builtin_seeder_registry().names());
  CHECK(has_pagmo_seeder(sprout::offered_seeders(none)) == sprout::pagmo_seeders_available());
  if (sprout::pagmo_seeders_available()) {
    const auto registry = sprout::offered_seeders(none, {"pagmo:cmaes"});
    CHECK(registry.info("pagmo:cmaes").name == "pagmo:cmaes");
  } else {
    try {
      sprout::offered_seeders(none, {"pagmo:cmaes"});
      FAIL("a pagmo seeder was offered by a build without pagmo");
    } catch (const sprout::InputError& e) {
      CHECK(e.field() == "seeder");
      CHECK(sprout::test::contains(e.problem(), "built with pagmo2"));
    }
  }
}
