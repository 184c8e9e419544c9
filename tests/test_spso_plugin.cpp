// SPSO's cost model as a plugin (examples/spso_cost.hpp) on SPSO's own benchmark
// (examples/scenarios/spso.json): sprout's evaluation of SPSO's best paths gives the costs SPSO
// printed for them, and sprout plans on that cost.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {

const std::string kSpsoScenario = std::string(SPROUT_SOURCE_DIR) + "/examples/scenarios/spso.json";

}  // namespace

TEST_CASE("spso plugin: sprout eval gives SPSO's own costs for its best paths") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  // SPSO's best cost F for seeds 1-3 as its code printed them (../shared/data/spso/README.md); the
  // CSVs keep 6 decimals of the nodes, which moves F by about 1e-8 relative.
  const double published[] = {4691.969896, 4738.528811, 4686.254540};
  TempDir dir;
  for (int seed = 1; seed <= 3; ++seed) {
    CAPTURE(seed);
    const auto csv =
        dem.parent_path() / "spso" / ("spso-best-seed" + std::to_string(seed) + ".csv");
    const Run r =
        run_sprout(dir, "eval " + quoted(kSpsoScenario) + " --plugin " +
                            quoted(SPROUT_SPSO_PLUGIN) + " --path " + quoted(csv.string()));
    check_clean(r);
    REQUIRE(r.code == 0);
    const json j = parse_json(r.out);
    CHECK(j.at("feasible") == true);  // SPSO's paths are safe by sprout's checks too
    const double f = j.at("cost").at("total").get<double>();
    CHECK(std::fabs(f - published[seed - 1]) <= 1e-6 * published[seed - 1]);
    CHECK(j.at("weights").at("spso") == 1.0);
    CHECK(j.at("weights").at("length") == 0.0);
  }
}

TEST_CASE("spso plugin: planned on SPSO's cost, the path is feasible and scored by it alone") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  TempDir dir;
  const Run r = run_sprout(dir, "plan " + quoted(kSpsoScenario) + " --plugin " +
                                    quoted(SPROUT_SPSO_PLUGIN) + " --seed 2 --iterations 60");
  check_clean(r);
  REQUIRE(r.code == 0);
  const json j = parse_json(r.out);
  REQUIRE(j.at("feasible") == true);
  CHECK(j.at("path").size() == 12);  // the term's 12 waypoints, from evaluation.samples
  // The term's surrogate has its own gradient (spso_surrogate.hpp): no finite differences.
  CHECK_FALSE(j.contains("finite_difference_gradients"));
  // Z is F alone: the built-in terms weigh 0, so Z equals the spso term's value.
  CHECK(j.at("cost").at("total") == j.at("cost").at("spso"));
  CHECK(contains(r.err, "Z = "));
  CHECK(contains(r.err, "(spso "));
  CHECK_FALSE(contains(r.err, "length"));      // weight 0: not in the summary
  CHECK(contains(r.err, "polished from Z "));  // 12 control points for 12 waypoints: it runs
}

TEST_CASE("spso plugin: the polish lowers F below SPSO's own best of seed 1, refined within 10 %") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  TempDir dir;
  const Run r = run_sprout(dir, "plan " + quoted(kSpsoScenario) + " --plugin " +
                                    quoted(SPROUT_SPSO_PLUGIN) + " --seed 2 --refine-within 0.1");
  check_clean(r);
  REQUIRE(r.code == 0);
  const json j = parse_json(r.out);
  REQUIRE(j.at("feasible") == true);
  const json& refine = j.at("stages").at(1);
  REQUIRE(refine.at("stage") == "refine");
  // Only the candidates within 10 % of the best are refined; the others keep their seeds.
  bool skipped = false;
  for (const auto& c : refine.at("candidates")) skipped |= c.at("status") == "skipped";
  CHECK(skipped);
  const json& polish = refine.at("polish");
  CHECK(polish.at("status") == "ok");
  CHECK(polish.at("moves").get<int>() > 0);
  CHECK(polish.at("evaluations").get<int>() <= 1000 + 100);
  CHECK(polish.at("cost").get<double>() < polish.at("before").get<double>());
  CHECK(polish.at("before") == refine.at("cost"));
  CHECK(j.at("cost").at("total") == polish.at("cost"));
  CHECK(j.at("cost").at("total").get<double>() < 4691.969896);  // SPSO's best of its seed 1
  CHECK(j.at("timing_ms").contains("polish"));
  // The summary line says what the polish did, so that the refiner is not credited with it.
  char polished[64];
  std::snprintf(polished, sizeof polished, "polished from Z %.2f",
                polish.at("before").get<double>());
  CHECK(contains(r.err, polished));
}
