// The comparison harness and what it writes: statistics from the runs, CSV, JSON, SVG figures
// (rendered with a real SVG renderer), and `sprout bench` as a user runs it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "cli_runner.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/bench/bench_report.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "svg_render.hpp"

using namespace sprout;
using namespace sprout::test;

namespace {

BenchResult small_bench() {
  const SeederRegistry registry = builtin_seeder_registry();
  BenchConfig config;
  config.scenarios = {test::paper()};
  config.seeders = {"mspgpp", "pgpp"};
  config.runs = 3;
  config.budget = Budget{6, 0, 0};
  std::vector<OptionValues> options;
  for (const auto& s : config.seeders) options.push_back(registry.default_options(s));
  return run_bench(config, registry, options, nullptr);
}

}  // namespace

TEST_CASE("bench: summaries are the statistics of the runs") {
  const BenchResult r = small_bench();
  REQUIRE(r.runs.size() == 6);
  REQUIRE(r.summaries.size() == 2);
  for (const auto& s : r.summaries) {
    CAPTURE(s.seeder);
    std::vector<double> z;
    for (const auto& run : r.runs) {
      if (run.seeder == s.seeder && run.feasible) z.push_back(run.best.total);
    }
    CHECK(s.feasible_runs == z.size());
    REQUIRE_FALSE(z.empty());
    std::sort(z.begin(), z.end());
    CHECK(s.best == z.front());
    CHECK(s.worst == z.back());
    CHECK(s.median == z[z.size() / 2]);  // 3 runs: the middle one
    CHECK(r.runs[s.best_run].best.total == s.best);
    CHECK(s.median_history.size() == 6);
  }
  // Seeds are first_seed + r.
  CHECK(r.runs[0].seed == 1);
  CHECK(r.runs[2].seed == 3);
}

TEST_CASE("bench: CSV, JSON and Markdown hold every run") {
  const BenchResult r = small_bench();
  const std::string csv = bench_csv(r);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 7);  // header + 6 runs
  CHECK(csv.rfind("scenario,seeder,seed,feasible,total", 0) == 0);
  const nlohmann::json j = bench_json(r);
  CHECK(j.at("runs").size() == 6);
  CHECK(j.at("runs")[0].at("history").size() == 6);
  CHECK(j.at("summaries").size() == 2);
  const std::string md = bench_markdown(r);
  CHECK(md.find("| mspgpp |") != std::string::npos);
  CHECK(md.find("| pgpp |") != std::string::npos);
  CHECK(md.find("time / mspgpp") != std::string::npos);
}

TEST_CASE("bench: the figures render as pictures") {
  TempDir dir;
  const BenchResult r = small_bench();
  const auto scenario = test::paper();
  CHECK(renders(dir, bench_convergence_svg(r, "paper"), "convergence"));
  CHECK(renders(dir, bench_top_view_svg(r, *scenario), "paths"));
}

TEST_CASE("bench cli: writes the table and the files, refuses bad settings") {
  TempDir dir;
  const auto out = dir.file("bench");
  Run r = run_sprout(dir, "bench paper --seeders mspgpp,pgpp --runs 2 --iterations 4 --out " +
                              quoted(out.string()));
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "| mspgpp |"));
  for (const char* f :
       {"summary.md", "runs.csv", "bench.json", "convergence-paper.svg", "paths-paper.svg"}) {
    CAPTURE(f);
    CHECK(std::filesystem::exists(out / f));
  }
  check_bad_input(run_sprout(dir, "bench --seeders mspgpp,nonesuch --runs 1"), {"--seeder"});
  check_bad_input(run_sprout(dir, "bench --seeders mspgpp --set pgpp.step=3"), {"--set"});
  check_bad_input(run_sprout(dir, "bench --seeders mspgpp --set mspgpp.stepp=3"), {"--set"});
  check_bad_input(run_sprout(dir, "bench --runs 0"), {"--runs"});
}

TEST_CASE("bench cli: --refine adds a refined row for each seeder, never worse") {
  TempDir dir;
  const auto out = dir.file("bench");
  const Run r = run_sprout(dir,
                           "bench paper --seeders mspgpp --runs 2 --iterations 5 --refine nlopt"
                           " --out " +
                               quoted(out.string()));
  check_clean(r);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "| mspgpp + nlopt:LD_SLSQP |"));
  const json j = parse_json(read_text(out / "bench.json"));
  REQUIRE(j.at("summaries").size() == 2);
  const json& seeded = j.at("summaries")[0];
  const json& refined = j.at("summaries")[1];
  CHECK(refined.at("seeder") == "mspgpp + nlopt:LD_SLSQP");
  CHECK(refined.at("median").get<double>() <= seeded.at("median").get<double>());
  CHECK(refined.at("best").get<double>() <= seeded.at("best").get<double>());
}

TEST_CASE(
    "bench: a refined run counts the seeding's, the shortcut's and the refiner's evaluations") {
  const SeederRegistry registry = builtin_seeder_registry();
  const RefinerRegistry refiners = builtin_refiner_registry();
  BenchConfig config;
  config.scenarios = {test::paper()};
  config.seeders = {"mspgpp"};
  config.runs = 1;
  config.budget = Budget{6, 0, 0};
  config.threads = 1;
  config.refiner_name = "nlopt:LD_SLSQP";
  config.refiner = refiners.create(config.refiner_name, refiners.default_options("nlopt:LD_SLSQP"));
  config.refine_budget = {100, 0, 0};
  const BenchResult bench =
      run_bench(config, registry, {registry.default_options("mspgpp")}, nullptr);
  REQUIRE(bench.runs.size() == 2);  // the seeded run and the refined one

  // The same plan as the bench makes it.
  const Problem problem{std::make_shared<const Objective>(test::paper()), config.spline};
  PlanRequest request;
  request.seeding = SeedRequest{config.first_seed, config.budget, config.candidates, 1};
  request.refine_budget = config.refine_budget;
  request.threads = 1;
  const auto seeder = registry.create("mspgpp", registry.default_options("mspgpp"));
  const PlanResult plan = plan_path(problem, *seeder, config.refiner.get(), request);
  REQUIRE(plan.shortcut.has_value());
  REQUIRE(plan.refinement.has_value());
  std::size_t expected = plan.seeding.evaluations + plan.shortcut->evaluations;
  for (const auto& r : plan.refinement->reports) expected += r.evaluations;
  CHECK(plan.shortcut->evaluations > 0);
  CHECK(bench.runs[0].evaluations == plan.seeding.evaluations);
  CHECK(bench.runs[1].evaluations == expected);
}
