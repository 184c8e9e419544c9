// Defaults that scale with the problem (issue 16, docs/algorithms.md "Defaults that scale with the
// problem"): MSPGPP's step, bond and search_radius and RRT's step are derived from the scenario
// when left at 0, are the paper's values on the paper's map, and let the default plan succeed on
// maps from 500 m to 50 km. A plan that fails still reports a path and says what to change.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "cli_runner.hpp"
#include "plant_growth/growth_scale.hpp"
#include "rrt/rrt_tree.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_report.hpp"
#include "test_support.hpp"

using namespace sprout;

namespace {

// The paper's layout (Table 1: box, endpoints, four spheres) stretched in x and y so that start
// and target are `km` apart, the threats' radii with it; the altitude band stays the paper's
// 100-400 m, as a UAV's does on any map. Flat: no terrain.
std::string scaled_paper_json(double km) {
  const double f = km * 1000 / paper_distance();
  const auto xy = [f](double x, double y, double z) {
    return "[" + std::to_string(x * f) + ", " + std::to_string(y * f) + ", " + std::to_string(z) +
           "]";
  };
  std::string threats;
  const double table[4][3] = {{400, 450, 20}, {480, 370, 20}, {560, 290, 30}, {300, 300, 30}};
  for (const auto& t : table) {
    threats += std::string(threats.empty() ? "" : ", ") + "{\"center\": " + xy(t[0], t[1], 300) +
               ", \"radius\": " + std::to_string(t[2] * f) + "}";
  }
  return "{\"name\": \"scaled-" + std::to_string(km) + "km\", \"bounds\": {\"x\": [0, " +
         std::to_string(1045 * f) + "], \"y\": [0, " + std::to_string(879 * f) +
         "], \"z\": [0, 400]}, \"start\": " + xy(100, 100, 300) +
         ", \"target\": " + xy(850, 750, 250) + ", \"threats\": [" + threats + "]}";
}

std::shared_ptr<const Scenario> scaled_paper(const test::TempDir& dir, double km) {
  return std::make_shared<const Scenario>(
      load_scenario_file(dir.write("scaled.json", scaled_paper_json(km))));
}

struct PlannedRun {
  PlanResult result;
  nlohmann::json report;
  std::string summary;  // the stderr line
};

// `sprout plan` as the command line runs it: the set-up's defaults (MSPGPP and SLSQP) but the
// seed and the settings given.
PlannedRun plan_default(const std::shared_ptr<const Scenario>& scenario, std::uint64_t seed,
                        const std::vector<std::string>& settings = {},
                        const std::string& seeder = "mspgpp") {
  PlanSetup setup;
  setup.seed = seed;
  setup.seeder = seeder;
  for (const auto& s : settings) setup.add_setting(s);
  setup.validate();
  const PlanAssembly a = build_plan(setup, builtin_seeder_registry(), builtin_refiner_registry());
  const auto objective = std::make_shared<const Objective>(scenario);
  const Problem problem{objective, a.spline};
  PlannedRun run{plan_path(problem, *a.seeder, a.refiner.get(), a.request), {}, {}};
  const PlanLabels labels = plan_labels(setup, a, scenario->name);
  run.report = plan_report_json(run.result, labels, *objective);
  run.summary = plan_summary_text(run.result, labels);
  return run;
}

ScenarioScale unlimited_scale(double distance) {
  return {distance, 1e9, std::numeric_limits<double>::infinity()};
}

}  // namespace

TEST_CASE("scaled defaults: the paper's map gives exactly the paper's lengths") {
  const auto paper_scenario = test::paper();  // held: test::paper() returns a fresh shared_ptr
  const Scenario& paper = *paper_scenario;
  const ScenarioScale scale = scale_of(paper);
  CHECK(scale.distance == paper_distance());
  CHECK(scale.band == 300);  // 100-400 m inside the box's 0-400 m
  CHECK(scale.smallest_hard_radius == doctest::Approx(100.0 / 3));  // R_o = 20 m (cost-model §2)
  const plant_growth::GrowthParams g = plant_growth::with_derived_lengths({}, scale);
  CHECK(g.step == 20.0);
  CHECK(g.bond == 10.0);
  CHECK(g.search_radius == 50.0);
  CHECK(rrt::with_derived_step({}, paper).step == 25.0);
}

TEST_CASE("scaled defaults: the lengths grow with the start-target distance, each bound holds") {
  using plant_growth::with_derived_lengths;
  const double d0 = paper_distance();
  SUBCASE("unbounded: all three in proportion to the distance") {
    const auto g = with_derived_lengths({}, unlimited_scale(20 * d0));
    CHECK(g.step == doctest::Approx(400));
    CHECK(g.bond == doctest::Approx(200));
    CHECK(g.search_radius == doctest::Approx(1000));
  }
  SUBCASE("a thin band keeps six layers of cubes in it") {
    ScenarioScale s = unlimited_scale(50 * d0);
    s.band = 300;
    const auto g = with_derived_lengths({}, s);
    CHECK(g.step == doctest::Approx(1000));
    CHECK(g.bond == doctest::Approx(50));
    CHECK(g.search_radius == doctest::Approx(250));
  }
  SUBCASE("small threats keep the cubes at half their hard radius") {
    ScenarioScale s = unlimited_scale(20 * d0);
    s.smallest_hard_radius = 30;
    const auto g = with_derived_lengths({}, s);
    CHECK(g.step == doctest::Approx(400));
    CHECK(g.bond == doctest::Approx(15));
    CHECK(g.search_radius == doctest::Approx(75));
  }
  SUBCASE("the RRT step follows the distance too") {
    const test::TempDir dir;
    const auto s = scaled_paper(dir, 20);
    const double d = (s->target - s->start).norm();  // about 20 km (the heights are not scaled)
    CHECK(d == doctest::Approx(20000).epsilon(0.01));
    CHECK(rrt::with_derived_step({}, *s).step == doctest::Approx(25.0 * d / d0));
  }
}

TEST_CASE("scaled defaults: a length set explicitly wins, and the later ones derive from it") {
  using plant_growth::with_derived_lengths;
  const ScenarioScale scale = unlimited_scale(20 * paper_distance());
  plant_growth::GrowthParams given;
  given.step = 200;
  auto g = with_derived_lengths(given, scale);
  CHECK(g.step == 200);
  CHECK(g.bond == 100);
  CHECK(g.search_radius == 500);
  given.bond = 30;
  g = with_derived_lengths(given, scale);
  CHECK(g.bond == 30);
  CHECK(g.search_radius == 150);
  given.search_radius = 70;
  g = with_derived_lengths(given, scale);
  CHECK(g.step == 200);
  CHECK(g.bond == 30);
  CHECK(g.search_radius == 70);
  rrt::RrtParams r;
  r.step = 40;
  CHECK(rrt::with_derived_step(r, *test::paper()).step == 40);
}

TEST_CASE("scaled defaults: the report shows the derived lengths as the options used") {
  const PlannedRun paper = plan_default(test::paper(), 1);
  REQUIRE(paper.result.found());
  CHECK(paper.report.at("options").at("step") == 20.0);
  CHECK(paper.report.at("options").at("bond") == 10.0);
  CHECK(paper.report.at("options").at("search_radius") == 50.0);
  CHECK(paper.report.at("derived_options") ==
        nlohmann::json::array({"search_radius", "bond", "step"}));
  // An explicit step is no longer derived; the others follow it.
  const PlannedRun set = plan_default(test::paper(), 1, {"step=30"});
  CHECK(set.report.at("options").at("step") == 30.0);
  CHECK(set.report.at("options").at("bond") == 15.0);
  CHECK(set.report.at("derived_options") == nlohmann::json::array({"search_radius", "bond"}));
}

namespace {

// Three seeds of the default plan on the scaled paper map, each feasible and no wild detour.
// Each (map, seed) plan is deterministic, so the test is too. What it stands for was measured
// over seeds 1-20 at each of the four sizes (docs/algorithms.md): 80 feasible plans of 80, so a
// default plan on these maps fails with probability below 3.7 % (95 % one-sided binomial bound,
// 1 - 0.05^(1/80)). Before issue 16 every plan at 20 and 50 km failed.
void check_default_plans_feasible(double km) {
  const test::TempDir dir;
  const auto s = scaled_paper(dir, km);
  for (const std::uint64_t seed : {1, 2, 3}) {
    CAPTURE(km);
    CAPTURE(seed);
    const PlannedRun run = plan_default(s, seed);
    CAPTURE(run.result.failure_reason());
    REQUIRE(run.result.found());
    const Evaluation& best = run.result.candidates.front().evaluation;
    CHECK(best.feasible);
    // Not a wild detour: within 10 % of the start-target distance (the paper's is 5 %).
    CHECK(best.term("length") < 1.1 * km * 1000);
  }
}

}  // namespace

TEST_CASE("scaled defaults: the default plan is feasible on a 500 m map") {
  check_default_plans_feasible(0.5);
}

TEST_CASE("scaled defaults: the default plan is feasible on a 5 km map") {
  check_default_plans_feasible(5);
}

TEST_CASE("scaled defaults: the default plan is feasible on a 20 km map") {
  check_default_plans_feasible(20);
}

TEST_CASE("scaled defaults: the default plan is feasible on a 50 km map") {
  check_default_plans_feasible(50);
}

TEST_CASE("scaled defaults: RRT's default plan is feasible at 5 and 20 km") {
  const test::TempDir dir;
  for (const double km : {5.0, 20.0}) {
    CAPTURE(km);
    const PlannedRun run = plan_default(scaled_paper(dir, km), 1, {}, "rrt");
    CAPTURE(run.result.failure_reason());
    CHECK(run.result.found());
  }
}

TEST_CASE("scaled defaults: a plan that fails reports the straight line and what to change") {
  const test::TempDir dir;
  const auto scenario = scaled_paper(dir, 20);
  const Scenario& s = *scenario;
  SUBCASE("MSPGPP with the paper's 20 m step on a 20 km map: the buds die on the way") {
    const PlannedRun run = plan_default(scenario, 1, {"step=20"});
    REQUIRE_FALSE(run.result.found());
    CHECK(run.result.straight_line_reported);
    REQUIRE(run.result.seeding.best_infeasible.size() == 1);
    CHECK(run.result.seeding.best_infeasible.front().path.size() == s.evaluation.samples);
    const std::string why = run.result.failure_reason();
    CAPTURE(why);
    CHECK(test::contains(why, "no path reached the target in 200 iteration(s)"));
    CHECK(test::contains(why, "max_age = 150 growths of step = 20 m"));
    CHECK(test::contains(why, "try --set step=400"));
    CHECK(test::contains(why, "straight start-target line is reported instead"));
    CHECK(test::contains(why, "hard radius"));  // what blocks it
    // The report carries the path and its cost terms, as docs/cli.md promises.
    CHECK(run.report.at("status") == "no feasible path");
    CHECK(run.report.at("path").size() == s.evaluation.samples);
    CHECK(run.report.at("cost").at("length").get<double>() ==
          doctest::Approx((s.target - s.start).norm()).epsilon(0.01));
    CHECK(run.report.at("message") == why);
  }
  SUBCASE("RRT whose trees give up too soon") {
    const PlannedRun run = plan_default(scenario, 1, {"max_samples=20"}, "rrt");
    REQUIRE_FALSE(run.result.found());
    const std::string why = run.result.failure_reason();
    CAPTURE(why);
    CHECK(test::contains(why, "no tree of 20 samples"));
    CHECK(test::contains(why, "--set max_samples=80"));
    CHECK(run.report.at("path").size() == s.evaluation.samples);
  }
}

TEST_CASE("scaled defaults: the command line exits 1 with the straight line in JSON and SVG") {
  const test::TempDir dir;
  const auto scenario = dir.write("scaled.json", scaled_paper_json(20));
  const test::Run plan =
      test::run_sprout(dir, "plan " + test::quoted(scenario.string()) +
                                " --set step=20 --iterations 20 --refine none --out " +
                                test::quoted(dir.file("r.json").string()) + " --svg " +
                                test::quoted(dir.file("r.svg").string()));
  test::check_clean(plan);
  CHECK(plan.code == 1);
  CAPTURE(plan.err);
  CHECK(test::contains(plan.err, "try --set step=400"));
  const auto report = test::parse_json(test::read_text(dir.file("r.json")));
  CHECK(report.at("status") == "no feasible path");
  CHECK(report.at("path").size() == 100);
  CHECK(test::contains(test::read_text(dir.file("r.svg")), "class=\"path\""));
}

TEST_CASE("scaled defaults: a feasible straight line stands as the seed when the seeder finds none") {
  // The 20 km layout without its threats: the straight line is feasible, while MSPGPP with the
  // paper's 20 m step cannot reach the target (its buds die after 150 growths, 3 km).
  const test::TempDir dir;
  auto layout = nlohmann::json::parse(scaled_paper_json(20));
  layout["threats"] = nlohmann::json::array();
  const auto scenario = std::make_shared<const Scenario>(
      load_scenario_file(dir.write("open.json", layout.dump())));
  const PlannedRun run = plan_default(scenario, 1, {"step=20"});
  REQUIRE(run.result.found());
  CHECK(run.result.straight_line_reported);
  CHECK(run.result.seeding.best_infeasible.empty());
  REQUIRE(run.result.seeding.candidates.size() == 1);
  const Candidate& seed = run.result.seeding.candidates.front();
  CHECK(seed.evaluation.feasible);
  CHECK(seed.evaluation.term("length") ==
        doctest::Approx((scenario->target - scenario->start).norm()).epsilon(1e-9));
  CHECK(test::contains(run.result.seed_stage.message, "stands as the seed"));
  CHECK(run.result.candidates.front().evaluation.feasible);
  CHECK(run.result.candidates.front().evaluation.total <= seed.evaluation.total);
  const auto& stages = run.report.at("stages");
  CHECK(stages.at(0).at("message") == run.result.seed_stage.message);
  CHECK(stages.at(0).at("cost").get<double>() == seed.evaluation.total);
  CAPTURE(run.summary);
  CHECK(test::contains(run.summary, "the straight start-target line is the seed, refined"));
}
