#pragma once
// The pagmo2 algorithms that sprout offers as seeders (`pagmo:<name>`), with their named options
// and how a sprout budget maps onto their generations (docs/pagmo.md "Budget").
#include <pagmo/algorithm.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sprout/pagmo/path_problem.hpp"
#include "sprout/pipeline/named_options.hpp"

namespace sprout::pagmo_adapter {

// How a sprout iteration maps onto the algorithm.
enum class Stepping {
  // One iteration is one call of evolve() for one generation. The algorithm either keeps its state
  // between calls (pagmo's `memory` flag: CMA-ES, xNES, SADE, DE1220, PSO, GACO) or has none beyond
  // the population (DE, SGA), so a run of G one-generation calls is the run of G generations.
  per_generation,
  // The algorithm has a schedule over its whole run (GWO's a falls from 2 to 0 over `gen`) or
  // state it resets on every call (ABC's trial counters): one evolve() for all the generations the
  // budget affords, and an iteration ends every evaluations_per_generation evaluations.
  whole_run,
};

// What an algorithm is made for: the generations it runs, its seed, and the size of the population
// it will evolve (GACO's archive must fit in it).
struct AlgorithmRun {
  unsigned generations = 1;
  unsigned seed = 1;
  std::size_t population = 0;
};

struct AlgorithmEntry {
  std::string name;  // registered as "pagmo:" + name
  std::string description;
  Form form = Form::penalty;  // the problem form the algorithm takes
  Stepping stepping = Stepping::per_generation;
  double evaluations_per_individual = 1;  // per generation, in units of the population size
  std::size_t min_population = 2;
  std::vector<OptionSpec> options;  // the algorithm's own (the seeder adds population, init)
  // The algorithm with those options (values made from `options`, perhaps with others) for that
  // run; throws InputError (field "options.<option>") for a combination the algorithm refuses.
  std::function<pagmo::algorithm(const OptionValues&, const AlgorithmRun&)> make;
};

// In the order `sprout list` shows them.
const std::vector<AlgorithmEntry>& algorithm_catalogue();

}  // namespace sprout::pagmo_adapter
