#pragma once
// What the `sprout` command uses of sprout::pagmo, as a table of function pointers: a shared
// build of the command does not link libsprout_pagmo but loads it on first use (a sprout module,
// sprout/base/module_loader.hpp), because pagmo, TBB and Boost.Serialization take 27 ms of every
// start-up. Includes no pagmo header, so the command line can use it.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "sprout/pagmo/pareto_front.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::pagmo_adapter {

// Each is the function of the same name (pareto_front.hpp, pareto_report.hpp). pagmo's seeders
// reach the library through sprout_pagmo_add_seeders (sprout/extension/pagmo_module.hpp).
struct PagmoOperations {
  void (*check_pareto_request)(const ParetoRequest& request);
  ParetoResult (*pareto_front)(const Problem& problem, const ParetoRequest& request,
                               RunControl* control);
  std::size_t (*weighted_optimum)(const ParetoResult& result, const std::vector<double>& weights);
  nlohmann::json (*pareto_json)(const ParetoResult& result, const std::vector<double>& weights);
  std::string (*pareto_members_csv)(const ParetoResult& result, const std::vector<double>& weights);
  std::string (*pareto_paths_csv)(const ParetoResult& result);
  std::string (*pareto_scatter_svg)(const ParetoResult& result, const std::vector<double>& weights,
                                    const std::string& title);
  std::string (*pareto_top_view_svg)(const ParetoResult& result, const std::vector<double>& weights,
                                     const Scenario& scenario);
};

}  // namespace sprout::pagmo_adapter

// The library's entry point for a host that loads it, looked up by this name.
#define SPROUT_PAGMO_ENTRY_SYMBOL "sprout_pagmo_operations"
extern "C" const sprout::pagmo_adapter::PagmoOperations* sprout_pagmo_operations();
