#pragma once
// The comparison harness behind `sprout bench`: every seeder on every scenario for R seeds under
// the same budget, with every run's figures kept (paper §IV-B, Table 5). Each run is one
// plan_path(), so a bench run plans, fails and splits its time as `sprout plan` does.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sprout/bench/run_statistics.hpp"  // median_of, and the summaries' statistics
#include "sprout/pipeline/planner.hpp"
#include "sprout/pipeline/refiner.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout {

struct BenchConfig {
  std::vector<std::shared_ptr<const Scenario>> scenarios;
  std::vector<std::string> seeders;
  std::size_t runs = 10;
  Budget budget{50, 0, 0};       // the paper compares at 50 iterations
  std::uint64_t first_seed = 1;  // run r uses seed first_seed + r
  SplineSpec spline;
  std::size_t candidates = 5;
  // When set, every seeder also appears as "<seeder> + <refiner_name>": the same seeding runs,
  // refined, so that the table compares with and without refinement in one run.
  std::shared_ptr<const Refiner> refiner;
  std::string refiner_name;
  // Refined as `sprout plan` refines (PlanSetup's refine_within), so that a bench's refined rows
  // are the command line's runs.
  RefineBudget refine_budget = [] {
    RefineBudget b;
    b.within = kDefaultRefineWithin;
    return b;
  }();
  // Threads of each run's seeding and candidates refined at once (0: one per core).
  std::size_t threads = 0;
  // The objective of each scenario (for example with a plugin's cost terms); when empty, the
  // paper's: Z1..Z4 with the scenario's weights.
  std::function<std::shared_ptr<const Objective>(std::shared_ptr<const Scenario>)> objective;
  // Optional: each run is reported to it as a task ("paper / mspgpp seed 3", run i of all) and
  // plans under it; a stop request ends the run in progress, which is left out (cut short, it is
  // not a run of the budget), and the bench with it (BenchResult::interrupted).
  RunControl* control = nullptr;
};

struct BenchRun {
  std::string scenario, seeder;
  std::uint64_t seed = 0;
  bool feasible = false;
  Evaluation best;         // of the best candidate (default when none)
  Waypoints best_path;     // empty when none
  std::string route;       // the best path's (route.hpp); empty when none
  std::size_t routes = 0;  // how many routes the candidates held
  std::vector<double> history;
  std::size_t iterations = 0, evaluations = 0, iterations_to_1pct = 0;
  double seconds = 0;         // seeding, plus refinement for a refined row
  double refine_seconds = 0;  // refinement alone
  // How plan_path's stages ended (refine_stage: refined rows only), e.g. a seeder that threw.
  StageOutcome seed_stage, refine_stage;
  // Why the run found no feasible path (PlanResult::failure_reason()), or that its refinement
  // failed; empty otherwise.
  std::string message;
};

struct BenchSummary {
  std::string scenario, seeder;
  std::size_t runs = 0, feasible_runs = 0;
  double best = 0, median = 0, worst = 0;  // over feasible runs; +inf when none
  double median_iterations_to_1pct = 0, median_seconds = 0, median_evaluations = 0;
  std::vector<double> median_history;  // per iteration, the median over runs (inf counts as inf)
  std::size_t best_run = 0;            // index into the runs of the lowest Z
};

struct BenchResult {
  std::vector<BenchRun> runs;
  std::vector<BenchSummary> summaries;  // scenario-major, in the order of the config
  // A stop request ended the bench early: the runs made so far are all there is, and the
  // summaries count them (BenchSummary::runs); the configurations not reached are absent.
  bool interrupted = false;
};

// progress(scenario, seeder, run index, run count) is called before each run.
using BenchProgress =
    std::function<void(const std::string&, const std::string&, std::size_t, std::size_t)>;

// Throws InputError naming the seeder or option when one is unknown, or for a request plan_path()
// refuses. A seeder or refiner that fails in a run does not stop the bench: that run is reported
// as plan_path() reports it (BenchRun::seed_stage, refine_stage, message).
BenchResult run_bench(const BenchConfig& config, const SeederRegistry& registry,
                      const std::vector<OptionValues>& options, const BenchProgress& progress);

}  // namespace sprout
