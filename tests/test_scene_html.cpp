// The 3-D page's generator (figures/scene_html.hpp) without a browser: what the scene data says
// (decimation, threat levels, broken limits), that the page is self-contained, and that bad input
// is refused before anything is written. tests/browser/ opens the pages in chromium.
#include <doctest/doctest.h>

#include <limits>
#include <regex>

#include "cli_runner.hpp"
#include "path_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/figures/scene_html.hpp"
#include "sprout/scenario/scenario.hpp"

using namespace sprout;
using namespace sprout::test;

namespace {

std::shared_ptr<const Objective> scene_objective(Scenario s) {
  return std::make_shared<const Objective>(std::make_shared<const Scenario>(std::move(s)));
}

SceneData one_path(const Waypoints& path, const std::string& label = "path") {
  SceneData d;
  d.title = "test";
  d.paths.push_back({label, "path", path, true});
  return d;
}

std::string refusal_field(const Objective& objective, const SceneData& data) {
  try {
    scene_html(objective, data);
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

}  // namespace

TEST_CASE(
    "scene: a 1045 x 879 terrain is drawn from every 5th node, its last row and column kept") {
  Scenario s = small_scenario();
  std::vector<float> heights(1045 * 879);
  for (std::size_t i = 0; i < heights.size(); ++i) heights[i] = static_cast<float>(i % 97);
  s.terrain = std::make_shared<const HeightField>(879, 1045, 1.0, -100.0, -100.0, heights);
  s.terrain_spec.kind = TerrainKind::dem;
  const auto objective = scene_objective(s);
  const json scene = scene_json(*objective, one_path({s.start, s.target}));
  const json& t = scene["terrain"];
  CHECK(t["stride"] == 5);
  CHECK(t["source_rows"] == 879);
  CHECK(t["source_cols"] == 1045);
  CHECK(t["xs"].size() == 210);  // 0, 5, ..., 1040 and the last column, 1044
  CHECK(t["ys"].size() == 177);  // 0, 5, ..., 875 and the last row, 878
  CHECK(t["xs"].back() == -100.0 + 1044);
  CHECK(t["ys"].back() == -100.0 + 878);
  CHECK(t["heights"].size() == 210 * 177);
  CHECK(t["heights"].size() <= kSceneTerrainNodes + 210 + 177 + 1);
  CHECK(t["heights"][1] == heights[5]);           // row 0, column 5
  CHECK(t["heights"][210] == heights[5 * 1045]);  // row 5, column 0
}

TEST_CASE("scene: a path's threat level, clearance and broken limits come from the cost model") {
  const auto objective = scene_objective(small_scenario(one_sphere()));  // hard 1, danger 10
  // Straight through the sphere's centre, then a 90 degree turn: level 1 inside the hard radius,
  // 0 beyond the danger radius, and the turn's two segments break the 45 degree yaw limit.
  const Waypoints path = {{-20, 0, 50}, {-5, 0, 50}, {0, 0, 50}, {0, 20, 50}, {20, 20, 50}};
  const json p = scene_json(*objective, one_path(path))["paths"][0];
  CHECK(p["threat"][0] == 0.0);
  CHECK(p["threat"][1].get<double>() == doctest::Approx((10.0 - 5) / 9).epsilon(1e-3));  // to 0.001
  CHECK(p["threat"][2] == 1.0);
  CHECK(p["clearance"][0].get<double>() == doctest::Approx(19));
  CHECK(p["clearance"][2].get<double>() == doctest::Approx(-1));
  CHECK(p["yaw"][2].get<double>() == doctest::Approx(90));
  CHECK(p["bad"] == json::array({0, 1, 1, 1}));  // yaw 90 at waypoints 2 and 3
  CHECK(p["broken_segments"] == 3);
  CHECK(p["evaluation"]["feasible"] == false);
  CHECK(p["evaluation"]["z"].is_null());  // infinite
  CHECK(p["agl"][0] == 50.0);             // no terrain: above z = 0
}

TEST_CASE("scene: the page is one self-contained file of classic scripts") {
  const auto objective = scene_objective(*paper());
  SceneData data = one_path(paper_route(objective->scenario()), "a </script> label & <b>");
  data.title = "title </script><script>alert(1)</script>";
  const std::string page = scene_html(*objective, data);
  CHECK(contains(page, "REVISION=\"111\""));  // three.js r111 is inside
  CHECK(contains(page, "THREE.OrbitControls"));
  CHECK_FALSE(contains(page, "type=\"module\""));
  // Nothing is fetched: no external script, style sheet or image.
  CHECK_FALSE(std::regex_search(page, std::regex(R"((src|href)\s*=\s*["']?(https?:)?//)")));
  // The user's words cannot end a script early: six <script> elements, six ends.
  std::size_t opened = 0, closed = 0;
  for (std::size_t at = 0; (at = page.find("<script", at)) != std::string::npos; ++at) ++opened;
  for (std::size_t at = 0; (at = page.find("</script>", at)) != std::string::npos; ++at) ++closed;
  CHECK(opened == 5);
  CHECK(closed == 5);
  CHECK(
      contains(page, "<title>title &lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt;</title>"));
}

TEST_CASE("scene: no threats and no path still make a page") {
  const auto objective = scene_objective(small_scenario());
  SceneData empty;
  empty.title = "nothing";
  const json scene = scene_json(*objective, empty);
  CHECK(scene["threats"].empty());
  CHECK(scene["paths"].empty());
  CHECK(scene["terrain"].is_null());
  CHECK(contains(scene_html(*objective, empty), "sprout-scene"));
}

TEST_CASE("scene: bad input is refused, naming the field") {
  const auto objective = scene_objective(small_scenario(one_sphere()));
  const Vec3 nan(std::numeric_limits<double>::quiet_NaN(), 0, 50);
  SUBCASE("a waypoint that is not a number") {
    SceneData data = one_path({{-20, 3, 50}, {0, 3, 50}, {20, 3, 50}});
    data.paths.push_back({"seed", "seed", {{-20, 3, 50}, nan, {20, 3, 50}}, true});
    CHECK(refusal_field(*objective, data) == "scene.paths[1] (seed)");
  }
  SUBCASE("an infinite waypoint") {
    const Vec3 inf(0, std::numeric_limits<double>::infinity(), 50);
    CHECK(refusal_field(*objective, one_path({{-20, 3, 50}, inf})) == "scene.paths[0] (path)");
  }
  SUBCASE("a path of one waypoint") {
    CHECK(refusal_field(*objective, one_path({{-20, 3, 50}})) == "scene.paths[0] (path)");
  }
  SUBCASE("a DEM that was never loaded") {
    Scenario s = small_scenario();
    s.terrain_spec.kind = TerrainKind::dem;
    s.terrain_spec.dem.file = "missing.tif";
    CHECK(refusal_field(*scene_objective(s), one_path({s.start, s.target})) == "scene.terrain");
  }
}

TEST_CASE("scene cli: --html is refused like every output, and no file is left behind") {
  TempDir dir;
  SUBCASE("a folder that does not exist") {
    const Run r = run_sprout(
        dir, "plan --iterations 2 --html " + quoted(dir.file("no/such/folder/p.html").string()));
    check_bad_input(r, {"--html", "does not exist"});
  }
  SUBCASE("the same file as --svg") {
    const std::string same = quoted(dir.file("same").string());
    check_bad_input(run_sprout(dir, "eval --straight --svg " + same + " --html " + same),
                    {"--html", "also named"});
    check_no_output_file(dir, "same");
  }
  SUBCASE("a path file with NaN") {
    dir.write("nan.csv", "x,y,z\n100,100,300\nnan,500,300\n850,750,250\n");
    const Run r = run_sprout(dir, "eval --path " + quoted(dir.file("nan.csv").string()) +
                                      " --html " + quoted(dir.file("p.html").string()));
    check_bad_input(r, {"nan.csv", "not a finite number"});
    check_no_output_file(dir, "p.html");
  }
  SUBCASE("a missing DEM") {
    const auto scenario = dir.write(
        "s.json", R"({"terrain": {"type": "dem", "file": "missing.tif", "cell_size": 1}})");
    const Run r = run_sprout(dir, "eval " + quoted(scenario.string()) + " --straight --html " +
                                      quoted(dir.file("p.html").string()));
    check_bad_input(r, {"terrain.file"});
    check_no_output_file(dir, "p.html");
  }
  SUBCASE("bench of two scenarios") {
    const auto other = dir.write("other.json", R"({"name": "other"})");
    const Run r = run_sprout(dir, "bench paper " + quoted(other.string()) +
                                      " --runs 1 --iterations 2 --html " +
                                      quoted(dir.file("b.html").string()));
    check_bad_input(r, {"--html", "one scenario"});
    check_no_output_file(dir, "b.html");
  }
}

TEST_CASE("scene cli: plan, eval and bench write a page") {
  TempDir dir;
  const Run plan = run_sprout(dir, "plan --iterations 5 --seed 3 --quiet --out - --html " +
                                       quoted(dir.file("plan.html").string()));
  CAPTURE(plan.err);
  REQUIRE(plan.code == 0);
  CHECK(contains(read_text(dir.file("plan.html")), "sprout plan: paper"));
  const Run eval =
      run_sprout(dir, "eval --straight --html " + quoted(dir.file("eval.html").string()));
  REQUIRE(eval.code == 0);
  CHECK(contains(read_text(dir.file("eval.html")), "\"straight line\""));
  const Run bench = run_sprout(dir, "bench --seeders pso,gwo --runs 1 --iterations 3 --html " +
                                        quoted(dir.file("bench.html").string()));
  CAPTURE(bench.err);
  REQUIRE(bench.code == 0);
  const std::string page = read_text(dir.file("bench.html"));
  CHECK(contains(page, "sprout bench: paper"));
  CHECK(contains(page, "\"role\":\"seeder\""));
}
