// The 3-D page (`--html`) in a real browser: headless chromium opens the file sprout wrote, the
// page publishes what it drew, and the test holds that to the scenario; then it reads the
// screenshot at the projected start, target and a path point, which must not be background.
// Without chromium every case reports itself skipped (exit 77, SKIP_RETURN_CODE); without the
// shared DEM its case does. Timings are printed, not asserted (docs/cli.md gives them).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "browser/chromium_runner.hpp"

using namespace sprout::test;

namespace {

// The scene JSON sprout inlined in the page: what the page was asked to draw.
json scene_of(const std::string& page) {
  const std::string open = "<script id=\"sprout-scene\" type=\"application/json\">";
  const std::size_t at = page.find(open);
  REQUIRE(at != std::string::npos);
  const std::size_t end = page.find("</script>", at);
  REQUIRE(end != std::string::npos);
  return json::parse(page.substr(at + open.size(), end - at - open.size()));
}

// The same hue up to lighting: a lit surface is its colour scaled, so the shares of red, green
// and blue in the sum stay close.
bool same_hue(const std::array<int, 3>& pixel, const json& colour) {
  const double p = pixel[0] + pixel[1] + pixel[2] + 1e-9;
  const double c = colour[0].get<double>() + colour[1].get<double>() + colour[2].get<double>();
  double most = 0;
  for (int i = 0; i < 3; ++i)
    most = std::max(most, std::abs(pixel[i] / p - colour[i].get<double>() / c));
  return most < 0.08;
}

bool differs(const std::array<int, 3>& a, const json& b) {
  int most = 0;
  for (int i = 0; i < 3; ++i) most = std::max(most, std::abs(a[i] - b[i].get<int>()));
  return most > 12;  // antialiasing blends an edge; a drawn object differs by far more
}

// What every page must show of the scene it was given, read from the page and its screenshot.
void check_drawn(const json& scene, const BrowserRun& run, const std::filesystem::path& png) {
  CAPTURE(run.err.substr(0, 2000));
  REQUIRE(run.status == 0);
  REQUIRE_MESSAGE(run.stats.is_object(), "the page published nothing: " << run.dom.substr(0, 500));
  const json& s = run.stats;
  REQUIRE_MESSAGE(!s.contains("error"), s.value("error", ""));
  CHECK(s["ready"] == true);
  const std::size_t threats = scene["threats"].size();
  std::size_t spheres = 0, waypoints = 0;
  for (const auto& t : scene["threats"]) spheres += t["shape"] == "sphere" ? 1 : 0;
  for (const auto& p : scene["paths"]) waypoints += p["points"].size();
  CHECK(s["threats"] == threats);
  CHECK(s["spheres"] == spheres);
  CHECK(s["cylinders"] == threats - spheres);
  CHECK(s["threat_meshes"] == 2 * threats);  // hard and danger radius each
  CHECK(s["paths"] == scene["paths"].size());
  CHECK(s["tubes"] == scene["paths"].size());
  CHECK(s["waypoints"] == waypoints);
  if (scene["terrain"].is_object()) {
    const std::size_t rows = scene["terrain"]["ys"].size(), cols = scene["terrain"]["xs"].size();
    CHECK(s["terrain_grid"] == json::array({rows, cols}));
    CHECK(s["terrain_triangles"] == 2 * (rows - 1) * (cols - 1));
  } else {
    CHECK(s["terrain_triangles"] == 0);
  }
  CHECK(s["drawn_triangles"].get<double>() > 0);
  CHECK(s["viewport"] == json::array({kViewWidth, kViewHeight}));

  REQUIRE(std::filesystem::file_size(png) > 1000);
  const json& background = s["background"];
  std::size_t probed = 0;
  for (const auto& probe : s["probes"]) {
    CAPTURE(probe.dump());
    const double x = probe["x"], y = probe["y"];
    const bool inside = x >= 0 && y >= 0 && x < kViewWidth && y < kViewHeight;
    REQUIRE_MESSAGE(inside, probe["name"] << " is outside the view");
    // The page's own read-back of its WebGL frame, and the screenshot the browser took.
    const json& rgba = probe["rgba"];
    CHECK(differs({rgba[0], rgba[1], rgba[2]}, background));
    const auto pixel = screenshot_pixel(png, static_cast<int>(x), static_cast<int>(y));
    const std::string screenshot_rgb =
        std::to_string(pixel[0]) + "," + std::to_string(pixel[1]) + "," + std::to_string(pixel[2]);
    CAPTURE(screenshot_rgb);
    CHECK(differs(pixel, background));
    // The screenshot shows what the page read back from WebGL; an unhidden marker is drawn in
    // its own colour there.
    CHECK_FALSE(differs(pixel, rgba));
    if (!probe["colour"].is_null() && probe["occluded"] == false) {
      CHECK(same_hue(pixel, probe["colour"]));
    }
    ++probed;
  }
  CHECK(probed == (scene["paths"].empty() ? 2u : 3u));
  MESSAGE("browser " << run.seconds << " s, page ready after " << s["ready_ms"].get<double>()
                     << " ms (scene built and drawn in " << s["build_ms"].get<double>() << " ms), "
                     << s["drawn_triangles"] << " triangles drawn");
}

// The screenshot is kept beside the suite (build/tests/scene-NAME.png) for a human to look at.
std::filesystem::path kept_screenshot(const std::string& name) {
  return std::filesystem::current_path() / ("scene-" + name + ".png");
}

}  // namespace

TEST_CASE("browser: the page of a plan of paper draws its terrain, threats, endpoints and paths") {
  const std::string chromium = chromium_or_skip();
  TempDir dir;
  const auto page = dir.file("paper.html");
  const Run plan = run_sprout(
      dir, "plan paper --seed 1 --iterations 30 --refine nlopt --quiet --html " +
               quoted(page.string()) + " --out " + quoted(dir.file("result.json").string()));
  CAPTURE(plan.err);
  REQUIRE(plan.code == 0);
  const json scene = scene_of(read_text(page));
  REQUIRE(scene["threats"].size() == 4);
  REQUIRE(scene["paths"].size() >= 2);  // the refined path and its seed
  CHECK(scene["paths"][0]["role"] == "path");
  CHECK(scene["paths"][1]["role"] == "seed");
  const auto png = kept_screenshot("paper");
  check_drawn(scene, open_in_chromium(chromium, page, png, dir), png);
}

TEST_CASE("browser: a scene without threats or terrain still draws") {
  const std::string chromium = chromium_or_skip();
  TempDir dir;
  const auto scenario = dir.write(
      "open.json",
      R"({"name": "open", "threats": [], "start": [100, 100, 200], "target": [900, 700, 250]})");
  const auto page = dir.file("open.html");
  const Run eval = run_sprout(dir, "eval " + quoted(scenario.string()) + " --straight --html " +
                                       quoted(page.string()) + " --out " +
                                       quoted(dir.file("eval.json").string()));
  CAPTURE(eval.err);
  REQUIRE(eval.code == 0);
  const json scene = scene_of(read_text(page));
  REQUIRE(scene["threats"].empty());
  REQUIRE(scene["terrain"].is_null());
  const auto png = kept_screenshot("open");
  check_drawn(scene, open_in_chromium(chromium, page, png, dir), png);
}

TEST_CASE("browser: 200 threats over the 1045 x 879 DEM draw from a decimated terrain") {
  const std::string chromium = chromium_or_skip();
  if (shared_dem().empty())
    skip_test("../shared/data/ChrismasTerrain.tif is not beside this checkout");
  TempDir dir;
  const auto page = dir.file("dem-200.html");
  const std::string scenario = SPROUT_SOURCE_DIR "/examples/scenarios/paper-dem-200.json";
  const Run eval =
      run_sprout(dir, "eval " + quoted(scenario) + " --straight --html " + quoted(page.string()) +
                          " --out " + quoted(dir.file("eval.json").string()));
  CAPTURE(eval.err);
  REQUIRE(eval.code == 0);
  const json scene = scene_of(read_text(page));
  REQUIRE(scene["threats"].size() == 200);
  const json& terrain = scene["terrain"];
  CHECK(terrain["source_cols"] == 1045);
  CHECK(terrain["source_rows"] == 879);
  CHECK(terrain["stride"] == 5);
  const auto png = kept_screenshot("dem-200");
  const BrowserRun run = open_in_chromium(chromium, page, png, dir);
  check_drawn(scene, run, png);
  MESSAGE("page of " << std::filesystem::file_size(page) / 1024 << " KiB");
}
