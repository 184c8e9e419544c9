// Progress and interruption (issue 16, part 3; run_control.hpp): every stage reports to the
// caller's RunControl and ends at its next check once a stop is requested, and the plan, the
// refiners and the bench return the best so far, marked interrupted.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "scenario_fixtures.hpp"
#include "sprout/bench/bench_harness.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

struct RunControlPlan {
  std::shared_ptr<const Scenario> scenario = test::paper();
  PlanAssembly assembly;
  Problem problem;

  explicit RunControlPlan(const std::string& refiner = "nlopt", std::size_t iterations = 200)
      : assembly(assemble(refiner, iterations)),
        problem{std::make_shared<const Objective>(scenario), assembly.spline} {}

  static PlanAssembly assemble(const std::string& refiner, std::size_t iterations) {
    PlanSetup setup;
    setup.refiner = refiner;
    setup.iterations = iterations;
    setup.validate();
    return build_plan(setup, builtin_seeder_registry(), builtin_refiner_registry());
  }
  PlanResult run(RunControl& control) {
    PlanRequest request = assembly.request;
    request.control = &control;
    return plan_path(problem, *assembly.seeder, assembly.refiner.get(), request);
  }
};

}  // namespace

TEST_CASE("run control: an uninterrupted plan reports every seeding iteration and candidate") {
  RunControlPlan plan;
  RunControl control;
  const PlanResult r = plan.run(control);
  REQUIRE(r.found());
  CHECK_FALSE(r.interrupted);
  std::size_t reports = 0;
  const Progress last = control.latest(&reports);
  // One report per seeding iteration, one at the shortcut's start, one per refined candidate.
  const std::size_t n = r.refinement->reports.size();
  CHECK(reports == r.seeding.iterations + 1 + n);
  CHECK(last.stage == "refine");
  CHECK(last.step == n);
  CHECK(last.steps == n);
  CHECK(last.best == r.candidates.front().evaluation.total);
}

TEST_CASE("run control: a stop before the plan ends the seeding at once, and nothing is refined") {
  RunControlPlan plan;
  RunControl control;
  control.request_stop();
  const PlanResult r = plan.run(control);
  CHECK(r.interrupted);
  CHECK(r.seeding.stop_reason == "interrupted");
  CHECK(r.seeding.iterations == 0);
  CHECK_FALSE(r.refinement.has_value());
}

TEST_CASE("run control: a stop from another thread mid-seeding keeps the best path so far") {
  RunControlPlan plan("nlopt", 1000000);  // far more iterations than the test waits for
  RunControl control;
  std::atomic<bool> finished{false};
  // The stop comes from a thread that watches the reports, as the command line's does.
  std::thread stopper([&] {
    Progress p;
    while (!finished.load() && (p = control.latest()).step < 30) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    control.request_stop();
  });
  const PlanResult r = plan.run(control);
  finished.store(true);
  stopper.join();
  CHECK(r.interrupted);
  CHECK(r.seeding.stop_reason == "interrupted");
  CHECK(r.seeding.iterations >= 30);
  CHECK(r.seeding.iterations < 1000000);
  REQUIRE(r.found());  // the paper's scenario has a feasible path within 30 iterations
  CHECK(r.candidates.front().evaluation.feasible);
  CHECK(r.refine_stage.status == "skipped");
  CHECK(r.refine_stage.message == "the run was interrupted");
  // The history holds one entry per iteration made, and its last is the best seed.
  CHECK(r.seeding.history.size() == r.seeding.iterations);
  CHECK(r.seeding.history.back() == r.candidates.front().evaluation.total);
}

TEST_CASE("run control: every built-in refiner ends at once on a stop and keeps the seeds") {
  RunControlPlan plan("none");
  RunControl quiet;
  const PlanResult seeded = plan.run(quiet);
  REQUIRE(seeded.found());
  for (const std::string name : {"nlopt", "nlopt:LD_LBFGS", "nlopt:LN_COBYLA", "ipopt"}) {
    CAPTURE(name);
    PlanSetup setup;
    setup.refiner = name;
    setup.validate();
    const PlanAssembly a = build_plan(setup, builtin_seeder_registry(), builtin_refiner_registry());
    RunControl control;
    control.request_stop();
    RefineBudget budget = a.request.refine_budget;
    budget.control = &control;
    // The solver itself, asked directly: it stops at its first check, saying why.
    const RefineProposal proposal = a.refiner->propose(plan.problem, seeded.candidates[0], budget);
    CHECK(proposal.status == "interrupted");
    CHECK(proposal.evaluations <= 2);  // Ipopt evaluates its start before its first check
    // refine(): no candidate is refined, each keeps its seed, and each is reported.
    const RefineResult refined = a.refiner->refine(plan.problem, seeded.candidates, budget, 2);
    REQUIRE(refined.reports.size() == seeded.candidates.size());
    for (const auto& report : refined.reports) {
      CHECK_FALSE(report.accepted);
      CHECK(report.after == report.before);
    }
    std::size_t reports = 0;
    const Progress last = control.latest(&reports);
    CHECK(reports == seeded.candidates.size());
    CHECK(last.step == seeded.candidates.size());
  }
}

TEST_CASE("run control: a stop ends the bench, and the run it cut short is left out") {
  BenchConfig config;
  config.scenarios = {test::paper()};
  config.seeders = {"pso", "gwo"};
  config.runs = 4;
  config.budget = {5, 0, 0};
  RunControl control;
  config.control = &control;
  std::size_t started = 0;
  // The third run's start asks for the stop: that run is cut short and left out.
  const BenchProgress stop_at_third = [&](const std::string&, const std::string&, std::size_t,
                                          std::size_t) {
    if (++started == 3) control.request_stop();
  };
  const SeederRegistry registry = builtin_seeder_registry();
  std::vector<OptionValues> options;
  for (const auto& s : config.seeders) options.push_back(registry.default_options(s));
  const BenchResult r = run_bench(config, registry, options, stop_at_third);
  CHECK(r.interrupted);
  CHECK(r.runs.size() == 2);
  REQUIRE(r.summaries.size() == 1);  // gwo never started
  CHECK(r.summaries[0].seeder == "pso");
  CHECK(r.summaries[0].runs == 2);
  const Progress last = control.latest();
  CHECK(last.tasks == 8);
  CHECK(last.task_index == 2);
  CHECK(last.task == "paper / pso seed 3");
}
