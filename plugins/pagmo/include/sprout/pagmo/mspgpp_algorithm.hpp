#pragma once
// MSPGPP as a pagmo2 user-defined algorithm (UDA): evolve() grows MSPGPP's candidate paths for the
// population's problem (a sprout PathProblem, any form) and lets them into the population in place
// of worse members (population_merge.hpp). A pagmo user can then chain it with pagmo's algorithms,
// or with sprout's refiners through RefineAlgorithm, or put it on an island of an archipelago:
//
//   pagmo::population pop(pagmo::problem(PathProblem(problem)), 20, 1);
//   pop = pagmo::algorithm(MspgppAlgorithm(200, 5, 1)).evolve(pop);    // MSPGPP's seeds in
//   pop = pagmo::algorithm(pagmo::cmaes(100, ...)).evolve(pop);        // then CMA-ES from them
//
// Deterministic: call i (0-based) of evolve() on one object grows with seed + i, so repeated
// calls (islands, chains) do not repeat one another, and a copy repeats its original.
#include <pagmo/population.hpp>
#include <pagmo/threading.hpp>

#include <cstdint>
#include <string>

#include "sprout/pipeline/named_options.hpp"

namespace sprout::pagmo_adapter {

class MspgppAlgorithm {
 public:
  // MSPGPP's defaults (sprout list), 200 growth runs, 5 candidates, seed 1.
  MspgppAlgorithm();
  // options: the mspgpp seeder's (`sprout list`); empty means its defaults.
  explicit MspgppAlgorithm(std::size_t iterations, std::size_t candidates = 5,
                           std::uint64_t seed = 1, OptionValues options = {});

  // Throws std::invalid_argument when the population's problem is not a sprout PathProblem.
  pagmo::population evolve(pagmo::population pop) const;
  void set_seed(unsigned seed);
  std::string get_name() const { return "MSPGPP: multi-strategy plant growth (sprout)"; }
  std::string get_extra_info() const;
  // Copies may run in different threads; one object counts its calls (mutable), so not
  // concurrently.
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }

  // Of the last evolve(): exact evaluations MSPGPP spent (not counted in the problem's fevals) and
  // how many of its candidates entered the population.
  std::size_t last_evaluations() const { return last_evaluations_; }
  std::size_t last_entered() const { return last_entered_; }

 private:
  std::size_t iterations_ = 200, candidates_ = 5;
  std::uint64_t seed_ = 1;
  OptionValues options_;
  mutable std::uint64_t calls_ = 0;
  mutable std::size_t last_evaluations_ = 0, last_entered_ = 0;
};

}  // namespace sprout::pagmo_adapter
