// What the plan figure says about the geometry, read back from its SVG text: how a path clears a
// threat disk it crosses under or over, cylinders drawn as cylinders, a profile whose terrain
// reaches as far as every path, and the figure of an evaluation (no history: no convergence
// panel, the path's Z in the caption). Expected values come from the scenario, not the figure.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "scenario_fixtures.hpp"
#include "sprout/figures/plan_figure.hpp"
#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_figures.hpp"
#include "svg_render.hpp"

using namespace sprout;
using namespace sprout::test;

namespace {

// A flat box without terrain: a sphere on the line y = 500 at x = 350, and a cylinder from
// z = 0 to 150 at x = 650.
Scenario sphere_and_cylinder() {
  nlohmann::json doc = {
      {"bounds", {{"x", {0, 1000}}, {"y", {0, 1000}}, {"z", {0, 500}}}},
      {"start", {100, 500, 200}},
      {"target", {900, 500, 200}},
      {"altitude", {{"min", 0}, {"max", 500}}},
      {"threats",
       {{{"center", {350, 500, 300}}, {"radius", 40}, {"hard_radius", 50}, {"danger_radius", 80}},
        {{"shape", "cylinder"},
         {"center", {650, 500}},
         {"radius", 30},
         {"hard_radius", 40},
         {"danger_radius", 60},
         {"z_min", 0},
         {"z_max", 150}}}},
  };
  return parse_scenario(doc, ".");
}

// Along y = 500: at z = `over_sphere` across the sphere's disk, at z = 250 across the cylinder's.
Waypoints line_at(double over_sphere) {
  return {{100, 500, 200}, {250, 500, over_sphere}, {450, 500, over_sphere},
          {550, 500, 250}, {750, 500, 250},         {900, 500, 200}};
}

// The text of every element with class="css_class" (from the tag's start to its end).
std::vector<std::string> elements_of(const std::string& svg, const std::string& css_class) {
  std::vector<std::string> out;
  const std::string needle = "class=\"" + css_class + "\"";
  for (auto at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) {
    const auto begin = svg.rfind('<', at);
    const auto end = svg.find('>', at);
    out.push_back(svg.substr(begin, end - begin + 1));
  }
  return out;
}

// The points of a polyline or polygon element, as (x, y) pairs.
std::vector<std::pair<double, double>> points_in(const std::string& element) {
  std::vector<std::pair<double, double>> out;
  const auto begin = element.find("points=\"");
  if (begin == std::string::npos) return out;
  const char* p = element.c_str() + begin + 8;
  while (*p && *p != '"') {
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p || *end != ',') break;
    const double y = std::strtod(end + 1, &end);
    out.emplace_back(x, y);
    p = end;
    while (*p == ' ') ++p;
  }
  return out;
}

// The profile group of the figure (drawn last) and the x range of its clip box.
struct ProfileText {
  std::string text;
  double left = 0, right = 0;
};
ProfileText profile_of(const std::string& svg) {
  ProfileText out;
  const auto at = svg.find("class=\"profile\"");
  REQUIRE(at != std::string::npos);
  out.text = svg.substr(at);
  const auto clip = out.text.find("<clipPath");
  REQUIRE(clip != std::string::npos);
  double w = 0;
  REQUIRE(std::sscanf(out.text.c_str() + out.text.find("x=\"", clip), "x=\"%lf\"", &out.left) == 1);
  REQUIRE(std::sscanf(out.text.c_str() + out.text.find("width=\"", clip), "width=\"%lf\"", &w) ==
          1);
  out.right = out.left + w;
  return out;
}

}  // namespace

TEST_CASE("plan figure: a path under a sphere and over a cylinder says how it clears each") {
  TempDir dir;
  const Scenario scenario = sphere_and_cylinder();
  REQUIRE(scenario.zones.size() == 2);
  const ThreatZone& sphere = scenario.zones[0];
  const ThreatZone& cylinder = scenario.zones[1];
  PlanFigureData data;
  data.title = "clearance";
  data.path = line_at(100);
  data.seed = line_at(120);
  data.history = {900, 800};
  const std::string svg = plan_figure_svg(scenario, data);

  // Straight under the sphere's centre the gap is smallest: from z = 100 up to the bottom of the
  // danger sphere. Over the cylinder: from its top down to z = 250.
  const double under = sphere.center.z() - sphere.radii.danger - 100;
  const double over = 250 - cylinder.z_max;
  REQUIRE(under > 0);
  REQUIRE(over > 0);
  CHECK(contains(svg, ">passes " + svg::tick_label(under) + " m under<"));
  CHECK(contains(svg, ">passes " + svg::tick_label(over) + " m over<"));
  CHECK(occurrences(svg, "class=\"clearance\"") == 2);  // the path's; the seed's are not labelled
  CHECK(occurrences(svg, "class=\"path-clear\"") == 2);
  CHECK(occurrences(svg, "class=\"seed-clear\"") == 2);
  CHECK(contains(svg, "under/over a threat"));
  CHECK(renders(dir, svg, "clearance"));

  SUBCASE("a path through the sphere is in it, not under it") {
    data.path = line_at(sphere.center.z());
    data.seed.reset();
    const std::string through = plan_figure_svg(scenario, data);
    CHECK(occurrences(through, "class=\"clearance\"") == 1);
    CHECK_FALSE(contains(through, "m under<"));
    CHECK(contains(through, ">passes " + svg::tick_label(over) + " m over<"));
  }
  SUBCASE("a path beside every disk has nothing to say") {
    data.path = {scenario.start, {500, 900, 200}, scenario.target};
    data.seed.reset();
    const std::string beside = plan_figure_svg(scenario, data);
    CHECK_FALSE(contains(beside, "class=\"clearance\""));
    CHECK_FALSE(contains(beside, "under/over a threat"));
  }
}

TEST_CASE("bench's top view: paths under or over a threat are lighter there, and say so") {
  const Scenario scenario = sphere_and_cylinder();
  const std::string svg = top_view_svg(
      "paths", scenario, {{"under and over", line_at(100)}, {"through", line_at(300)}});
  CHECK(occurrences(svg, "class=\"path-clear\"") == 3);  // 2 + the second's over the cylinder
  CHECK_FALSE(contains(svg, "class=\"clearance\""));     // one label per path would crowd it
  CHECK(contains(svg, "under/over a threat"));
  CHECK(contains(svg, "cylinder: hard radius"));
}

TEST_CASE("plan figure: a cylinder is hatched from above and a rectangle in the profile") {
  TempDir dir;
  const Scenario scenario = sphere_and_cylinder();
  PlanFigureData data;
  data.title = "shapes";
  data.path = line_at(300);  // through both zones' sections
  const std::string svg = plan_figure_svg(scenario, data);
  CHECK(occurrences(svg, "class=\"threat-hard cylinder\" fill=\"url(#cylinder-hatch)\"") == 1);
  CHECK(occurrences(svg, "class=\"threat-hard sphere\"") == 1);
  CHECK(occurrences(svg, "<pattern id=\"cylinder-hatch\"") == 1);  // defined once, used thrice
  CHECK(contains(svg, "cylinder: hard radius"));
  CHECK(contains(svg, "sphere: hard radius"));

  // Each section polygon: the top edge forwards, the bottom edge back. A cylinder's top is flat
  // (its z_max), a sphere's a chord.
  const auto cylinders = elements_of(svg, "section-cylinder");
  const auto spheres = elements_of(svg, "section-sphere");
  REQUIRE(cylinders.size() == 2);  // danger and hard
  REQUIRE(spheres.size() == 2);
  for (const auto& e : cylinders) {
    const auto p = points_in(e);
    REQUIRE(p.size() >= 4);
    const double top = p.front().second, bottom = p.back().second;
    for (std::size_t k = 0; k < p.size() / 2; ++k) CHECK(p[k].second == doctest::Approx(top));
    for (std::size_t k = p.size() / 2; k < p.size(); ++k) {
      CHECK(p[k].second == doctest::Approx(bottom));
    }
  }
  for (const auto& e : spheres) {
    const auto p = points_in(e);
    REQUIRE(p.size() >= 6);
    CHECK(p[p.size() / 4].second != doctest::Approx(p.front().second));
  }
  CHECK(renders(dir, svg, "shapes"));
}

TEST_CASE("plan figure: the profile's terrain reaches as far as every path, inside the panel") {
  const Scenario scenario = parse_scenario(builtin_scenario_document("paper"), ".");
  REQUIRE(scenario.terrain);
  PlanFigureData data;
  data.title = "a seed longer than the path";
  data.path = {scenario.start, scenario.target};
  data.seed = Waypoints{scenario.start, {200, 800, 300}, {800, 200, 300}, scenario.target};
  data.history = {1000};
  const ProfileText profile = profile_of(plan_figure_svg(scenario, data));

  // Every point of every element of the profile's plot lies inside the panel's x range.
  std::size_t lists = 0;
  for (auto at = profile.text.find("points=\""); at != std::string::npos;
       at = profile.text.find("points=\"", at + 1)) {
    ++lists;
    for (const auto& p : points_in(profile.text.substr(at))) {
      CHECK(p.first >= profile.left - 1.01);
      CHECK(p.first <= profile.right + 1.01);
    }
  }
  CHECK(lists >= 4);
  // The seed is the longer: its line ends at the right edge, and so does the ground beneath it.
  const auto seed = points_in(elements_of(profile.text, "seed-profile").at(0));
  const auto seed_ground = elements_of(profile.text, "seed-ground");
  REQUIRE(seed.size() == data.seed->size());
  REQUIRE(seed_ground.size() == 1);
  const auto ground = points_in(seed_ground[0]);
  REQUIRE_FALSE(ground.empty());
  CHECK(seed.back().first == doctest::Approx(profile.right));
  CHECK(ground.back().first == doctest::Approx(seed.back().first));
  CHECK(ground.front().first == doctest::Approx(profile.left));
  // The path's own ground (filled) ends where the path does, short of the seed's end.
  const auto path = points_in(elements_of(profile.text, "path-profile").at(0));
  const auto path_ground = points_in(elements_of(profile.text, "ground-line").at(0));
  CHECK(path_ground.back().first == doctest::Approx(path.back().first));
  CHECK(path.back().first < seed.back().first);
}

TEST_CASE("plan figure: without a history no convergence panel, and the caption is shown") {
  const Scenario scenario = sphere_and_cylinder();
  PlanFigureData data;
  data.title = "an evaluation";
  data.caption = "feasible, Z = 1234.56";
  data.path = line_at(100);
  const std::string svg = plan_figure_svg(scenario, data);
  CHECK(contains(svg,
                 "class=\"caption\" text-anchor=\"middle\" font-size=\"13\" fill=\"#333\">"
                 "feasible, Z = 1234.56<"));
  CHECK_FALSE(contains(svg, "convergence of the seeder"));
  CHECK_FALSE(contains(svg, "no history"));
  CHECK_FALSE(contains(svg, "class=\"history\""));
  CHECK_FALSE(contains(svg, "iteration"));

  data.history = {1300, 1250};
  data.caption.clear();
  const std::string planned = plan_figure_svg(scenario, data);
  CHECK(contains(planned, "convergence of the seeder"));
  CHECK_FALSE(contains(planned, "class=\"caption\""));
}

TEST_CASE("cli: eval --svg of a path that is not feasible says so, without a history panel") {
  TempDir dir;
  const Run r =
      run_sprout(dir, "eval paper --straight -q --svg " + quoted(dir.file("e.svg").string()) +
                          " --out " + quoted(dir.file("e.json").string()));
  REQUIRE(r.code == 0);
  const json report = parse_json(read_text(dir.file("e.json")));
  const std::string svg = read_text(dir.file("e.svg"));
  CHECK(renders(dir, svg, "eval"));
  CHECK_FALSE(contains(svg, "convergence of the seeder"));
  CHECK_FALSE(contains(svg, "no history"));
  REQUIRE_FALSE(report.at("feasible").get<bool>());  // the straight line cuts a hard radius
  CHECK(contains(svg, ">not feasible<"));
  CHECK(contains(svg, "class=\"details\" fill=\"#333\">why: "));
}

TEST_CASE("cli: eval --svg of a feasible path shows its Z") {
  TempDir dir;
  auto file = [&](const std::string& name) { return quoted(dir.file(name).string()); };
  Run r = run_sprout(dir, "plan paper --iterations 20 --refine none -q --out " + file("r.json"));
  REQUIRE(r.code == 0);
  r = run_sprout(dir, "eval paper --path " + file("r.json") + " -q --svg " + file("e.svg") +
                          " --out " + file("e.json"));
  REQUIRE(r.code == 0);
  const json report = parse_json(read_text(dir.file("e.json")));
  REQUIRE(report.at("feasible").get<bool>());
  char z[64];
  std::snprintf(z, sizeof z, "%.2f", report.at("cost").at("total").get<double>());
  const std::string svg = read_text(dir.file("e.svg"));
  CHECK(contains(svg,
                 "class=\"caption\" text-anchor=\"middle\" font-size=\"13\" fill=\"#333\">"
                 "feasible, Z = " +
                     std::string(z) + "<"));
  CHECK(contains(svg, ">terms: length "));
  CHECK_FALSE(contains(svg, "convergence of the seeder"));
  CHECK(renders(dir, svg, "eval-feasible"));
}
