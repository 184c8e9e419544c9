// pagmo's algorithms as sprout seeders (the conformance suite runs them too, see
// tests/conformance_registry.hpp): the registry, the budget mapping, the start, CMA-ES on `paper`,
// and the command line's plan and bench with them.
#include <doctest/doctest.h>

#include "cli_runner.hpp"
#include "pagmo_fixtures.hpp"
#include "spec_tolerance.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/pagmo/algorithm_catalogue.hpp"
#include "sprout/pagmo/pagmo_seeder.hpp"
#include "sprout/pagmo/pagmo_seeders.hpp"

using namespace sprout;

namespace {

SeederRegistry pagmo_registry() {
  SeederRegistry r;
  pagmo_adapter::register_pagmo_seeders(r);
  return r;
}

SeedResult run(const std::string& name, Budget budget, std::uint64_t seed = 3,
               const std::vector<std::string>& settings = {}) {
  const SeederRegistry r = pagmo_registry();
  OptionValues o = r.default_options(name);
  for (const auto& s : settings) o.assign(s);
  return r.create(name, o)->seed(test::paper_problem(), SeedRequest{seed, budget, 5});
}

}  // namespace

TEST_CASE("pagmo seeders: the issue's algorithms are registered") {
  const auto names = pagmo_registry().names();
  for (const char* n :
       {"pagmo:cmaes", "pagmo:de", "pagmo:sade", "pagmo:pso", "pagmo:gwo", "pagmo:abc"}) {
    CAPTURE(n);
    CHECK(std::find(names.begin(), names.end(), n) != names.end());
  }
}

TEST_CASE("pagmo seeders: pagmo's CMA-ES finds a feasible path on the paper scenario") {
  const SeedResult r = run("pagmo:cmaes", Budget{60, 0, 0}, 1);
  REQUIRE(r.found());
  const Candidate& best = r.candidates.front();
  const Evaluation e = test::paper_problem().objective->evaluate(best.path);
  CHECK(e.feasible);
  CHECK(e.total == test::spec_exact(best.evaluation.total));
  // It searches, not only keeps its start: the best beats the initial population's.
  CHECK(r.history.back() < r.history.front());
}

TEST_CASE("pagmo seeders: a sprout budget maps onto generations") {
  SUBCASE("one generation per iteration, population evaluations each") {
    const SeedResult r = run("pagmo:de", Budget{7, 0, 0}, 3, {"population=12"});
    CHECK(r.iterations == 7);
    CHECK(r.evaluations == 7 * 12);
  }
  SUBCASE("ABC: a generation is twice the population") {
    const SeedResult r = run("pagmo:abc", Budget{6, 0, 0}, 3, {"population=10"});
    CHECK(r.iterations == 6);
    CHECK(r.evaluations == 10 + 5 * 20);
  }
  SUBCASE("GWO's schedule is planned from the evaluation budget") {
    const SeedResult r = run("pagmo:gwo", Budget{1000000, 230, 0}, 3, {"population=20"});
    CHECK(r.stop_reason == "evaluations");
    // 20 to start, then ceil(210 / 20) = 11 generations: the whole schedule, no more.
    CHECK(r.evaluations == 20 + 11 * 20);
    CHECK(r.iterations == 12);
  }
}

TEST_CASE("pagmo seeders: sprout's detours or pagmo's uniform start, each deterministic") {
  const SeedResult detours = run("pagmo:pso", Budget{1, 0, 0});
  const SeedResult uniform = run("pagmo:pso", Budget{1, 0, 0}, 3, {"uniform_init=on"});
  const SeedResult uniform_again = run("pagmo:pso", Budget{1, 0, 0}, 3, {"uniform_init=on"});
  REQUIRE(detours.found());
  CHECK(uniform.history == uniform_again.history);
  // Uniform control points zig-zag across the box: most of them collide; the detours do not.
  CHECK(uniform.infeasible_offers > detours.infeasible_offers);
}

TEST_CASE("pagmo seeders: option combinations the algorithm refuses are input errors") {
  const SeederRegistry r = pagmo_registry();
  OptionValues o = r.default_options("pagmo:gaco");
  o.assign("ker=30");  // more than the population of 20
  CHECK_THROWS_WITH_AS(r.create("pagmo:gaco", o), doctest::Contains("ker"), InputError);
  CHECK_THROWS_AS(r.default_options("pagmo:cmaes").assign("population=3"), InputError);
}

TEST_CASE("pagmo seeders: the options are the population's, then the algorithm's, declared once") {
  const SeederRegistry r = pagmo_registry();
  for (const pagmo_adapter::AlgorithmEntry& entry : pagmo_adapter::algorithm_catalogue()) {
    const std::string name = "pagmo:" + entry.name;
    CAPTURE(name);
    const auto population = pagmo_adapter::population_options(entry);
    std::vector<OptionSpec> expected = population.specs();
    expected.insert(expected.end(), entry.options.begin(), entry.options.end());
    const std::vector<OptionSpec>& listed = r.info(name).options;
    REQUIRE(listed.size() == expected.size());
    for (std::size_t i = 0; i < listed.size(); ++i) {
      CHECK(listed[i].name == expected[i].name);
      CHECK(listed[i].default_value == expected[i].default_value);
      CHECK(listed[i].min == expected[i].min);
      CHECK(listed[i].max == expected[i].max);
    }
    // The defaults listed are PopulationParams' own, and what a seeder with no --set is built of.
    const pagmo_adapter::PopulationParams d;
    const OptionValues defaults = r.default_options(name);
    CHECK(population.values_of(population.apply(defaults)) == population.values_of(d));
    CHECK(population.specs()[0].default_value == static_cast<double>(d.population));
    CHECK_NOTHROW(entry.make(defaults, {1, 1, d.population}));
  }
}

TEST_CASE("pagmo seeders: sprout plan and bench run them through the same pipeline") {
  test::TempDir dir;
  const auto plan = test::run_sprout(
      dir, "plan paper --seeder pagmo:cmaes --iterations 15 --set population=12 --out " +
               test::quoted(dir.file("plan.json").string()));
  test::check_clean(plan);
  CHECK(plan.code == 0);
  const auto j = test::parse_json(test::read_text(dir.file("plan.json")));
  CHECK(j.at("seeder") == "pagmo:cmaes");
  CHECK(j.at("stages").size() == 2);  // seeded, then refined by the default refiner
  CHECK(j.at("stages")[1].at("method") == "nlopt:LD_SLSQP");
  CHECK(j.at("options").at("population") == 12);

  const auto bench = test::run_sprout(
      dir,
      "bench paper --seeders mspgpp,pso,pagmo:pso,pagmo:cmaes --runs 2 --iterations 4 "
      "--set pso.swarm=20");
  test::check_clean(bench);
  CHECK(bench.code == 0);
  for (const char* row : {"| mspgpp |", "| pso |", "| pagmo:pso |", "| pagmo:cmaes |"}) {
    CAPTURE(row);
    CHECK(test::contains(bench.out, row));
  }
  const auto list = test::run_sprout(dir, "list");
  CHECK(test::contains(list.out, "pagmo:cmaes"));
  const auto bad = test::run_sprout(dir, "plan paper --seeder pagmo:cmaez");
  test::check_bad_input(bad, {"--seeder", "pagmo:cmaes"});
}
