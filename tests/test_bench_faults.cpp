// `sprout bench` plans each run with plan_path(): a seeder that throws in one run is reported for
// that run as `sprout plan` reports it, and the other runs go on.
#include <doctest/doctest.h>

#include <stdexcept>

#include "scenario_fixtures.hpp"
#include "sprout/bench/bench_report.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

// MSPGPP, but for one seed, where it throws as a faulty seeder of the user's own might.
class FlakySeeder final : public Seeder {
 public:
  static constexpr std::uint64_t kFailingSeed = 2;
  explicit FlakySeeder(std::unique_ptr<Seeder> inner) : inner_(std::move(inner)) {}
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override {
    if (request.seed == kFailingSeed) throw std::runtime_error("injected seeder fault");
    return inner_->seed(problem, request);
  }

 private:
  std::unique_ptr<Seeder> inner_;
};

SeederRegistry registry_with_flaky() {
  SeederRegistry registry = builtin_seeder_registry();
  SeederInfo mspgpp = registry.info("mspgpp");
  registry.add({"flaky",
                "MSPGPP that throws for seed 2",
                {},
                mspgpp.options,
                [mspgpp](const OptionValues& o) -> std::unique_ptr<Seeder> {
                  return std::make_unique<FlakySeeder>(mspgpp.create(o));
                }});
  return registry;
}

}  // namespace

TEST_CASE("bench faults: a seeder that throws in one run is reported as plan reports it") {
  const SeederRegistry registry = registry_with_flaky();
  const RefinerRegistry refiners = builtin_refiner_registry();
  BenchConfig config;
  config.scenarios = {test::paper()};
  config.seeders = {"flaky"};
  config.runs = 3;  // seeds 1, 2, 3
  config.budget = Budget{6, 0, 0};
  config.threads = 1;
  config.refiner = refiners.create("nlopt:LD_SLSQP", refiners.default_options("nlopt:LD_SLSQP"));
  config.refiner_name = "nlopt:LD_SLSQP";
  config.refine_budget = RefineBudget{100, 0, 0};
  const std::vector<OptionValues> options = {registry.default_options("flaky")};
  BenchResult r;
  REQUIRE_NOTHROW(r = run_bench(config, registry, options, nullptr));
  REQUIRE(r.runs.size() == 6);  // 3 seeded rows, then 3 refined ones

  // What `sprout plan` makes of the failing run.
  PlanRequest request;
  request.seeding = SeedRequest{FlakySeeder::kFailingSeed, config.budget, config.candidates, 1};
  request.refine_budget = config.refine_budget;
  request.threads = 1;
  const auto seeder = registry.create("flaky", options.front());
  const PlanResult plan = plan_path(test::paper_problem(), *seeder, config.refiner.get(), request);
  REQUIRE(plan.seed_stage.status == "failed");
  REQUIRE_FALSE(plan.found());

  for (const BenchRun& run : r.runs) {
    CAPTURE(run.seeder);
    CAPTURE(run.seed);
    if (run.seed != FlakySeeder::kFailingSeed) {
      CHECK(run.feasible);
      CHECK(run.seed_stage.status == "ok");
      CHECK(run.message.empty());
      continue;
    }
    CHECK_FALSE(run.feasible);
    CHECK(run.seed_stage.status == plan.seed_stage.status);
    CHECK(run.seed_stage.message == plan.seed_stage.message);
    CHECK(run.message == plan.failure_reason());
    CHECK(run.evaluations == 0);
  }
  // The refined row of the failing run has nothing to refine, as plan's refine stage says.
  const BenchRun& refined_failure = r.runs[3 + (FlakySeeder::kFailingSeed - 1)];
  REQUIRE(refined_failure.seeder == "flaky + nlopt:LD_SLSQP");
  CHECK(refined_failure.refine_stage.status == plan.refine_stage.status);
  CHECK(refined_failure.refine_stage.message == plan.refine_stage.message);

  // The summary counts the failing run as infeasible; the JSON says why, as plan's does.
  REQUIRE(r.summaries.size() == 2);
  CHECK(r.summaries[0].feasible_runs == 2);
  CHECK(r.summaries[0].runs == 3);
  const nlohmann::json j = bench_json(r);
  const nlohmann::json& failed = j.at("runs")[FlakySeeder::kFailingSeed - 1];
  CHECK(failed.at("feasible") == false);
  CHECK(failed.at("message") == plan.failure_reason());
  CHECK_FALSE(j.at("runs")[0].contains("message"));
}
