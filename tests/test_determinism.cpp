// The same scenario, seed and options give byte-identical result JSON, timings aside (they are
// all in one "timing_ms" object): for every seeder, every refiner after MSPGPP, and whatever
// the number of threads seeding and refining the candidates.
#include <doctest/doctest.h>

#include "cli_runner.hpp"
#include "conformance_registry.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_json.hpp"

using namespace sprout;

namespace {

std::string result_without_timing(const std::string& seeder_name, const std::string& refiner,
                                  std::size_t threads = 1) {
  const SeederRegistry seeders = test::conformance_registry();
  const RefinerRegistry refiners = builtin_refiner_registry();
  Problem problem{std::make_shared<const Objective>(test::paper()), SplineSpec{}};
  const auto seeder = seeders.create(seeder_name, seeders.default_options(seeder_name));
  const auto refine =
      refiner == "none" ? nullptr : refiners.create(refiner, refiners.default_options(refiner));
  PlanRequest request;
  request.seeding = {7, {15, 0, 0}, 3};
  request.refine_budget = {200, 0, 0};
  request.threads = threads;
  const PlanResult r = plan_path(problem, *seeder, refine.get(), request);
  nlohmann::json j = plan_result_to_json(r, {"paper", seeder_name, refiner, 7});
  REQUIRE(j.contains("timing_ms"));
  j.erase("timing_ms");
  return j.dump();
}

}  // namespace

TEST_CASE("determinism: every seeder gives the same result JSON twice") {
  for (const auto& name : test::conformance_registry().names()) {
    CAPTURE(name);
    CHECK(result_without_timing(name, "none") == result_without_timing(name, "none"));
  }
}

TEST_CASE("determinism: every refiner gives the same result JSON twice") {
  for (const auto& name : builtin_refiner_registry().names()) {
    CAPTURE(name);
    CHECK(result_without_timing("mspgpp", name) == result_without_timing("mspgpp", name));
  }
}

TEST_CASE("determinism: every seeder gives the same result JSON on 1, 2 and 3 threads") {
  for (const auto& name : test::conformance_registry().names()) {
    CAPTURE(name);
    const std::string one = result_without_timing(name, "none", 1);
    CHECK(one == result_without_timing(name, "none", 2));
    CHECK(one == result_without_timing(name, "none", 3));
  }
}

TEST_CASE("determinism: refining on 1 and on 2 threads gives the same result JSON") {
  for (const char* name : {"nlopt:LD_SLSQP", "ipopt"}) {
    CAPTURE(name);
    const std::string one = result_without_timing("mspgpp", name, 1);
    CHECK(one == result_without_timing("mspgpp", name, 2));
    // Something was refined, or the comparison would prove little.
    CHECK(one.find("\"accepted\":true") != std::string::npos);
  }
}

TEST_CASE("determinism: two runs of sprout plan write the same file but for timing_ms") {
  test::TempDir dir;
  std::string texts[2];
  const char* names[2] = {"first.json", "second.json"};
  for (int i = 0; i < 2; ++i) {
    const auto file = dir.file(names[i]);
    const auto r = test::run_sprout(
        dir, "plan --iterations 20 --seed 9 -q --out " + test::quoted(file.string()));
    REQUIRE(r.code == 0);
    auto j = test::parse_json(test::read_text(file));
    j.erase("timing_ms");
    texts[i] = j.dump();
  }
  CHECK(texts[0] == texts[1]);
}

TEST_CASE("determinism: sprout plan --threads 1 and --threads 2 write the same file") {
  test::TempDir dir;
  std::string texts[2];
  for (int threads : {1, 2}) {
    const auto file = dir.file("t" + std::to_string(threads) + ".json");
    const auto r = test::run_sprout(dir, "plan --iterations 20 --seed 3 -q --threads " +
                                             std::to_string(threads) + " --out " +
                                             test::quoted(file.string()));
    REQUIRE(r.code == 0);
    auto j = test::parse_json(test::read_text(file));
    j.erase("timing_ms");
    texts[threads - 1] = j.dump();
  }
  CHECK(texts[0] == texts[1]);
}
