#pragma once
// A pagmo2 algorithm as a sprout seeder: the same Seeder interface, budget, k distinct candidates,
// history and determinism as sprout's own (docs/pagmo.md "Budget").
//
// Iteration 1 scores the initial population (population evaluations); every later iteration is
// one generation of the algorithm (population evaluations, 2 x population for ABC). The budget is
// checked between iterations, as for every sprout seeder: a run may finish the iteration it is in,
// never start another. Every evaluation is an exact one, offered to the pool.
#include "sprout/pagmo/algorithm_catalogue.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout::pagmo_plugin {

class PagmoSeeder final : public Seeder {
 public:
  // options: the entry's options plus "population" and "uniform_init" (pagmo_seeders.cpp).
  PagmoSeeder(const AlgorithmEntry& entry, OptionValues options);
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  const AlgorithmEntry& entry_;
  OptionValues options_;
};

}  // namespace sprout::pagmo_plugin
