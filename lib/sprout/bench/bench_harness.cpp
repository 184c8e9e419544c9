#include "sprout/bench/bench_harness.hpp"

#include "sprout/bench/run_statistics.hpp"
#include "sprout/pipeline/planner.hpp"

namespace sprout {
namespace {

BenchSummary summarise(const std::vector<BenchRun>& runs, std::size_t first, std::size_t count) {
  std::vector<RunFigures> figures;
  for (std::size_t i = first; i < first + count; ++i) {
    const BenchRun& r = runs[i];
    figures.push_back({r.feasible, r.best.total, r.seconds, static_cast<double>(r.evaluations),
                       static_cast<double>(r.iterations_to_1pct), &r.history});
  }
  const RunStatistics statistics = run_statistics(figures);
  BenchSummary s;
  s.scenario = runs[first].scenario;
  s.seeder = runs[first].seeder;
  s.runs = statistics.runs;
  s.feasible_runs = statistics.feasible_runs;
  s.best = statistics.best;
  s.median = statistics.median;
  s.worst = statistics.worst;
  s.median_iterations_to_1pct = statistics.median_iterations_to_1pct;
  s.median_seconds = statistics.median_seconds;
  s.median_evaluations = statistics.median_evaluations;
  s.median_history = statistics.median_history;
  s.best_run = first + statistics.best_run;
  return s;
}

}  // namespace

BenchResult run_bench(const BenchConfig& config, const SeederRegistry& registry,
                      const std::vector<OptionValues>& options, const BenchProgress& progress) {
  BenchResult result;
  std::vector<std::unique_ptr<Seeder>> seeders;
  for (std::size_t k = 0; k < config.seeders.size(); ++k) {
    seeders.push_back(registry.create(config.seeders[k], options.at(k)));
  }
  const std::size_t all_runs = config.scenarios.size() * seeders.size() * config.runs;
  std::size_t plans_made = 0;  // for the progress report
  for (const auto& scenario : config.scenarios) {
    if (result.interrupted) break;
    const Problem problem{
        config.objective ? config.objective(scenario) : std::make_shared<const Objective>(scenario),
        config.spline};
    for (std::size_t k = 0; k < seeders.size() && !result.interrupted; ++k) {
      const std::size_t first = result.runs.size();
      std::vector<BenchRun> refined_runs;
      std::size_t made = 0;
      for (std::size_t r = 0; r < config.runs; ++r) {
        if (stop_requested(config.control)) {
          result.interrupted = true;
          break;
        }
        if (progress) progress(scenario->name, config.seeders[k], r, config.runs);
        const std::uint64_t seed = config.first_seed + r;
        if (config.control) {
          config.control->report_task(
              scenario->name + " / " + config.seeders[k] + " seed " + std::to_string(seed),
              plans_made, all_runs);
        }
        PlanRequest request;
        request.seeding = SeedRequest{seed, config.budget, config.candidates, config.threads};
        request.refine_budget = config.refine_budget;
        request.threads = config.threads;
        request.control = config.control;
        // One plan per run, as `sprout plan` makes it: the unrefined row is its seeding, the
        // refined row its result, so both rows share one seeding.
        const PlanResult plan = plan_path(problem, *seeders[k], config.refiner.get(), request);
        if (plan.interrupted) {
          // Cut short, the run is not one of the budget's: it would skew the statistics.
          result.interrupted = true;
          break;
        }
        const SeedResult& s = plan.seeding;
        BenchRun run;
        run.scenario = scenario->name;
        run.seeder = config.seeders[k];
        run.seed = seed;
        run.feasible = s.found();
        if (s.found()) {
          run.best = s.candidates.front().evaluation;
          run.best_path = s.candidates.front().path;
          run.route = s.candidates.front().route;
          run.routes = s.candidates.size();  // the pool holds one candidate per route
        } else {
          run.message = plan.failure_reason();
        }
        run.seed_stage = plan.seed_stage;
        run.history = s.history;
        run.iterations = s.iterations;
        run.evaluations = s.evaluations;
        run.iterations_to_1pct = s.iterations_to_within(0.01);
        run.seconds = plan.seed_stage.seconds;
        if (config.refiner) {
          BenchRun refined = run;
          refined.seeder = config.seeders[k] + " + " + config.refiner_name;
          refined.refine_stage = plan.refine_stage;
          if (plan.refinement) {
            refined.best = plan.candidates.front().evaluation;
            refined.best_path = plan.candidates.front().path;
            refined.route = plan.candidates.front().route;
            for (const auto& rep : plan.refinement->reports) refined.evaluations += rep.evaluations;
            // The shortcut the refiner started from spends exact evaluations too.
            if (plan.shortcut) refined.evaluations += plan.shortcut->evaluations;
            // The history is the seeding's; the refined cost is its last word.
            if (!refined.history.empty()) refined.history.back() = refined.best.total;
          }
          if (plan.refine_stage.status == "failed") {
            refined.message = "refinement failed: " + plan.refine_stage.message;
          }
          refined.refine_seconds = plan.refine_stage.seconds;
          refined.seconds += plan.refine_stage.seconds;
          refined_runs.push_back(std::move(refined));
        }
        result.runs.push_back(std::move(run));
        ++made;
        ++plans_made;
      }
      if (made == 0) break;
      result.summaries.push_back(summarise(result.runs, first, made));
      if (!refined_runs.empty()) {
        const std::size_t refined_first = result.runs.size();
        for (auto& run : refined_runs) result.runs.push_back(std::move(run));
        result.summaries.push_back(summarise(result.runs, refined_first, made));
      }
    }
  }
  return result;
}

}  // namespace sprout
