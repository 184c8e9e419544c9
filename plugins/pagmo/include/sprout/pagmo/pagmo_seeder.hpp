#pragma once
// A pagmo2 algorithm as a sprout seeder: the same Seeder interface, budget, k distinct candidates,
// history and determinism as sprout's own (docs/pagmo.md "Budget").
//
// Iteration 1 scores the initial population (population evaluations); every later iteration is
// one generation of the algorithm (population evaluations, 2 x population for ABC). The budget is
// checked between iterations, as for every sprout seeder: a run may finish the iteration it is in,
// never start another. Every evaluation is an exact one, offered to the pool.
#include "sprout/pagmo/algorithm_catalogue.hpp"
#include "sprout/pipeline/option_table.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout::pagmo_adapter {

// What every pagmo seeder sets besides its algorithm's own options.
struct PopulationParams {
  // Individuals; iteration 1 scores them all, each later one is a generation of the algorithm.
  std::size_t population = 20;
  bool uniform_init = false;  // pagmo's uniform draw over the box instead of sprout's detours
};

// The options "population" (at least the entry's min_population) and "uniform_init".
OptionTable<PopulationParams> population_options(const AlgorithmEntry& entry);

class PagmoSeeder final : public Seeder {
 public:
  // options: population_options(entry)'s, then the entry's own (pagmo_seeders.cpp).
  PagmoSeeder(const AlgorithmEntry& entry, OptionValues options);
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  const AlgorithmEntry& entry_;
  OptionValues options_;  // for entry_.make
  PopulationParams population_;
};

}  // namespace sprout::pagmo_adapter
