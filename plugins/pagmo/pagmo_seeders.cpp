#include "sprout/pagmo/pagmo_seeders.hpp"

#include <memory>

#include "sprout/pagmo/algorithm_catalogue.hpp"
#include "sprout/pagmo/pagmo_seeder.hpp"

namespace sprout::pagmo_adapter {
namespace {

// Every pagmo seeder's options: the population and its start, then the algorithm's own.
std::vector<OptionSpec> seeder_options(const AlgorithmEntry& entry) {
  std::vector<OptionSpec> options = population_options(entry).specs();
  options.insert(options.end(), entry.options.begin(), entry.options.end());
  return options;
}

}  // namespace

void register_pagmo_seeders(SeederRegistry& registry) {
  for (const AlgorithmEntry& entry : algorithm_catalogue()) {
    std::vector<std::string> capabilities = {"multi_candidate", "stochastic", "pagmo"};
    if (entry.form == Form::constrained) capabilities.push_back("constraints");
    registry.add({"pagmo:" + entry.name, entry.description, capabilities, seeder_options(entry),
                  [&entry](const OptionValues& options) -> std::unique_ptr<Seeder> {
                    return std::make_unique<PagmoSeeder>(entry, options);
                  }});
  }
}

}  // namespace sprout::pagmo_adapter
