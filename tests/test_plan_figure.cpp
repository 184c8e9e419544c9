// The figure of one planning run (plan_figure_svg): rendered by a real SVG renderer, and checked
// for the structure that could go wrong (one circle per threat radius, every waypoint drawn, only
// finite numbers, a reasonable size), on the paper scenario, the real DEM and a bare box.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "seed_fixtures.hpp"
#include "sprout/figures/plan_figure.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "svg_render.hpp"

using namespace sprout;
using namespace sprout::test;

namespace {

constexpr std::size_t kSizeLimit = 1'500'000;  // bytes, for a 1000 x 900 m DEM

// The best MSPGPP candidate refined by NLopt: the path and seed that `sprout plan` would draw.
PlanFigureData refined_plan(const Seeds& seeds, const std::string& title) {
  REQUIRE_FALSE(seeds.candidates.empty());
  const RefinerRegistry registry = builtin_refiner_registry();
  const RefineResult refined =
      registry.create("nlopt:LD_SLSQP", registry.default_options("nlopt:LD_SLSQP"))
          ->refine(seeds.problem, {seeds.candidates.front()}, RefineBudget{300, 0, 0});
  REQUIRE_FALSE(refined.candidates.empty());
  PlanFigureData data;
  data.title = title;
  data.path = refined.candidates.front().path;
  data.seed = seeds.candidates.front().path;
  data.history = seeds.history;
  data.final_z = refined.candidates.front().evaluation.total;
  return data;
}

// What every plan figure must have, whatever the scenario.
void check_structure(const std::string& svg, const Scenario& scenario, const PlanFigureData& data) {
  CHECK(svg.rfind("<svg ", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(no_non_finite(svg));
  CHECK(svg.size() < kSizeLimit);
  CHECK(occurrences(svg, "class=\"threat-hard ") == scenario.zones.size());  // then its shape
  CHECK(occurrences(svg, "class=\"threat-danger ") == scenario.zones.size());
  CHECK(points_of(svg, "path") == data.path.size());
  CHECK(points_of(svg, "path-profile") == data.path.size());
  CHECK(occurrences(svg, "class=\"start\"") == 1);
  CHECK(occurrences(svg, "class=\"target\"") == 1);
  CHECK((svg.find("class=\"relief\"") != std::string::npos) == (scenario.terrain != nullptr));
  if (data.seed) {
    CHECK(points_of(svg, "seed") == data.seed->size());
    CHECK(points_of(svg, "seed-profile") == data.seed->size());
  } else {
    CHECK(svg.find("class=\"seed") == std::string::npos);
  }
}

}  // namespace

TEST_CASE("plan figure: the paper scenario with a refined MSPGPP path, its seed and history") {
  TempDir dir;
  const Seeds& seeds = paper_seeds();
  const PlanFigureData data = refined_plan(seeds, "mspgpp + nlopt on paper");
  const Scenario& scenario = seeds.problem.scenario();
  REQUIRE(scenario.terrain);
  REQUIRE(scenario.zones.size() == 4);
  const std::string svg = plan_figure_svg(scenario, data);
  check_structure(svg, scenario, data);
  CHECK(svg.find("mspgpp + nlopt on paper") != std::string::npos);
  CHECK(occurrences(svg, "class=\"history\"") >= 1);
  CHECK(occurrences(svg, "class=\"mark\"") == 1);  // the refined Z across the convergence panel
  CHECK(renders(dir, svg, "plan-paper"));
}

TEST_CASE("plan figure: a box without terrain or threats, two waypoints, no seed, no history") {
  // No history (an evaluation's figure): no convergence panel at all.
  TempDir dir;
  const Scenario scenario = small_scenario();
  REQUIRE_FALSE(scenario.terrain);
  REQUIRE(scenario.zones.empty());
  PlanFigureData data;
  data.title = "bare <box> & \"quotes\"";
  data.path = {scenario.start, scenario.target};
  const std::string svg = plan_figure_svg(scenario, data);
  check_structure(svg, scenario, data);
  CHECK(svg.find("bare &lt;box&gt; &amp; &quot;quotes&quot;") != std::string::npos);
  CHECK(svg.find("convergence of the seeder") == std::string::npos);
  CHECK(svg.find("no history") == std::string::npos);
  CHECK(svg.find("class=\"mark\"") == std::string::npos);
  CHECK(renders(dir, svg, "plan-bare"));
}

TEST_CASE("plan figure: non-finite history, open-ended cylinders, altitude above terrain") {
  TempDir dir;
  nlohmann::json doc = builtin_scenario_document("paper");
  doc["altitude"]["reference"] = "terrain";
  doc["altitude"]["min"] = 20;
  doc["altitude"]["max"] = 300;
  // A cylinder without z_min / z_max reaches from -inf to +inf: its section must be clamped.
  doc["threats"].push_back({{"shape", "cylinder"}, {"center", {700, 500}}, {"radius", 25}});
  const Scenario scenario = parse_scenario(doc, ".");
  REQUIRE(scenario.zones.size() == 5);
  PlanFigureData data;
  data.title = "edge cases";
  // Straight through everything, high above the ground.
  for (int i = 0; i <= 20; ++i) {
    data.path.push_back(scenario.start + (scenario.target - scenario.start) * (i / 20.0));
  }
  data.seed = Waypoints{scenario.start, Vec3(700, 500, 390), scenario.target};
  const double inf = std::numeric_limits<double>::infinity();
  data.history = {inf, std::nan(""), inf, 2000, 1500, 1500, 1400};
  data.final_z = 1300;
  const std::string svg = plan_figure_svg(scenario, data);
  check_structure(svg, scenario, data);
  CHECK(renders(dir, svg, "plan-edge"));

  SUBCASE("a history that never became feasible") {
    data.history = {inf, inf, std::nan("")};
    data.final_z = std::nan("");
    const std::string never = plan_figure_svg(scenario, data);
    check_structure(never, scenario, data);
    CHECK(never.find("no feasible path in the history") != std::string::npos);
    CHECK(renders(dir, never, "plan-never"));
  }
}

TEST_CASE("plan figure: the real DEM scenario") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  TempDir dir;
  auto scenario = std::make_shared<const Scenario>(load_scenario_file(
      std::filesystem::path(SPROUT_SOURCE_DIR) / "examples/scenarios/paper-dem.json"));
  REQUIRE(scenario->terrain);
  const Seeds seeds = mspgpp_seeds(scenario);
  const PlanFigureData data = refined_plan(seeds, "mspgpp + nlopt on paper-dem");
  const std::string svg = plan_figure_svg(*scenario, data);
  check_structure(svg, *scenario, data);
  CHECK(renders(dir, svg, "plan-paper-dem"));
}
