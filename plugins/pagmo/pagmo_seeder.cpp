#include "sprout/pagmo/pagmo_seeder.hpp"

#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sprout/pagmo/initial_population.hpp"
#include "sprout/pagmo/recorded_problem.hpp"

namespace sprout::pagmo_adapter {
namespace {

// pagmo counts generations in an unsigned.
constexpr std::size_t kPagmoGenerationLimit = std::numeric_limits<unsigned>::max();

// Generations a whole-run algorithm is given after the initial population: the iterations left,
// or fewer when the evaluation budget runs out first (so that GWO's schedule ends with the budget).
std::size_t planned_generations(const Budget& budget, std::size_t spent, std::size_t per_gen) {
  std::size_t generations = budget.iterations > 0 ? budget.iterations - 1 : 0;
  if (budget.evaluations > 0) {
    const std::size_t left = budget.evaluations > spent ? budget.evaluations - spent : 0;
    generations = std::min(generations, (left + per_gen - 1) / per_gen);
  }
  return std::min(generations, kPagmoGenerationLimit);
}

}  // namespace

OptionTable<PopulationParams> population_options(const AlgorithmEntry& entry) {
  OptionTable<PopulationParams> t;
  t.integer("population", &PopulationParams::population, static_cast<double>(entry.min_population),
            100000,
            "individuals; iteration 1 scores them all, each later one is a generation of the "
            "algorithm")
      .flag("uniform_init", &PopulationParams::uniform_init,
            "start from pagmo's uniform draw over the box instead of sprout's smooth detours");
  return t;
}

PagmoSeeder::PagmoSeeder(const AlgorithmEntry& entry, OptionValues options)
    : entry_(entry),
      options_(std::move(options)),
      population_(population_options(entry).apply(options_)) {
  // Refuse bad option combinations now (InputError), not in the middle of a run.
  (void)entry_.make(options_, {1, 1, population_.population});
}

SeedResult PagmoSeeder::seed(const Problem& problem, const SeedRequest& request) const {
  const PathProblem path_problem(problem, entry_.form);
  SeedRecorder recorder(problem, request);
  RunTracker tracker(recorder, path_problem);
  const pagmo::problem recorded{RecordedProblem(&tracker)};
  const std::size_t size = population_.population;
  const Start start = population_.uniform_init ? Start::uniform : Start::detours;

  pagmo::population pop = initial_population(recorded, path_problem, size, start, request.seed);
  tracker.end_iteration();  // iteration 1: the initial population
  const unsigned seed = pagmo_seed(request.seed, 1);

  if (entry_.stepping == Stepping::per_generation) {
    const pagmo::algorithm algorithm = entry_.make(options_, {1, seed, size});
    while (recorder.may_continue()) {
      const std::size_t before = recorder.evaluations();
      pop = algorithm.evolve(pop);
      tracker.end_iteration();
      // A generation that evaluates nothing would repeat forever under an evaluation budget.
      if (recorder.evaluations() == before) break;
    }
  } else if (recorder.may_continue()) {
    const std::size_t per_gen = static_cast<std::size_t>(
        std::lround(entry_.evaluations_per_individual * static_cast<double>(size)));
    const std::size_t generations =
        planned_generations(request.budget, recorder.evaluations(), per_gen);
    if (generations > 0) {
      tracker.schedule(per_gen, generations - 1);
      try {
        entry_.make(options_, {static_cast<unsigned>(generations), seed, size}).evolve(pop);
      } catch (const StopRun&) {
        // The budget ended the run at an iteration boundary; the pool holds every candidate.
      }
      tracker.end_iteration();
    }
    recorder.may_continue();  // records why the run stopped
  }
  return recorder.finish();
}

}  // namespace sprout::pagmo_adapter
