#include "sprout/pagmo/pagmo_operations.hpp"

#include "sprout/base/module_loader.hpp"
#include "sprout/extension/pagmo_module.hpp"
#include "sprout/pagmo/pagmo_seeders.hpp"
#include "sprout/pagmo/pareto_report.hpp"

SPROUT_MODULE_VERSION(sprout_pagmo_operations);

extern "C" __attribute__((visibility("default"))) const sprout::pagmo_adapter::PagmoOperations*
sprout_pagmo_operations() {
  namespace p = sprout::pagmo_adapter;
  static const p::PagmoOperations operations{
      &p::check_pareto_request, &p::pareto_front,        &p::weighted_optimum,
      &p::pareto_json,          &p::pareto_members_csv,  &p::pareto_paths_csv,
      &p::pareto_scatter_svg,   &p::pareto_top_view_svg,
  };
  return &operations;
}

// What the library calls for pagmo's seeders (sprout/extension/pagmo_module.hpp).
SPROUT_MODULE_VERSION(sprout_pagmo_add_seeders);

extern "C" __attribute__((visibility("default"))) void sprout_pagmo_add_seeders(
    sprout::SeederRegistry& registry) {
  sprout::pagmo_adapter::register_pagmo_seeders(registry);
}
