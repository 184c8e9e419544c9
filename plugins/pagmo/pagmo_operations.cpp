#include "pagmo/pagmo_operations.hpp"

#include "pagmo/pagmo_seeders.hpp"
#include "pagmo/pareto_report.hpp"
#include "sprout/module_loader.hpp"

// Only a shared library is loaded as a module; a static one is linked, and has no version symbol
// to clash with another module's.
#ifndef SPROUT_PAGMO_LINKED
SPROUT_MODULE_VERSION();
#endif

extern "C" __attribute__((visibility("default"))) const sprout::pagmo_plugin::PagmoOperations*
sprout_pagmo_operations() {
  namespace p = sprout::pagmo_plugin;
  static const p::PagmoOperations operations{
      &p::register_pagmo_seeders, &p::check_pareto_request, &p::pareto_front,
      &p::weighted_optimum,       &p::pareto_json,          &p::pareto_members_csv,
      &p::pareto_paths_csv,       &p::pareto_scatter_svg,   &p::pareto_top_view_svg,
  };
  return &operations;
}
