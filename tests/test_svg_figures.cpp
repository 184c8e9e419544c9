// The building blocks of sprout's figures (numbers, escaping, ticks) and the single-panel figures
// of `sprout bench` (top view, convergence), rendered by a real SVG renderer.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "scenario_fixtures.hpp"
#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_figures.hpp"
#include "sprout/figures/svg_writer.hpp"
#include "svg_render.hpp"

using namespace sprout;
using namespace sprout::test;

TEST_CASE("svg: numbers are always finite, text is escaped") {
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {inf, -inf, std::nan("")}) {
    CAPTURE(x);
    CHECK(svg::num(x) == "0");
  }
  CHECK(svg::num(1.5) == "1.5");
  CHECK(svg::num(2.0) == "2");
  CHECK(svg::num(-0.001) == "0");
  CHECK(svg::num(-12.345) == "-12.35");  // %.2f rounding, no trailing zeros
  CHECK(svg::escape("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&apos;");
  // Non-finite points are dropped from point lists rather than written.
  CHECK(svg::point_list({{1, 2}, {std::nan(""), 3}, {4, inf}, {5, 6}}) == "1,2 5,6");
}

TEST_CASE("svg: ticks are nice, inside the range, and never -0") {
  const auto ticks = svg::nice_ticks(-0.3, 1045, 6);
  REQUIRE_FALSE(ticks.empty());
  CHECK(ticks.front() >= -0.3);
  CHECK(ticks.back() <= 1045);
  CHECK(ticks.front() == 0.0);
  CHECK_FALSE(std::signbit(ticks.front()));
  CHECK(svg::nice_ticks(std::nan(""), 1, 5).empty());
  const svg::Scale log = svg::Scale::logarithmic(900, 20000, 0, 100);
  for (double t : log.ticks(6)) {
    CHECK(t >= 900);
    CHECK(t <= 20000);
  }
  CHECK(log(900) == doctest::Approx(0));
  CHECK(log(20000) == doctest::Approx(100));
}

TEST_CASE("svg: the top view shows the relief, one circle per threat radius, every waypoint") {
  TempDir dir;
  const auto scenario = paper();
  const LabelledPath straight{"straight <line>", {scenario->start, scenario->target}, false};
  Waypoints bent{scenario->start, Vec3(300, 600, 300), scenario->target};
  const std::string svg =
      top_view_svg("paths & threats", *scenario, {straight, LabelledPath{"bent", bent, true}});
  CHECK(no_non_finite(svg));
  CHECK(svg.find("class=\"relief\"") != std::string::npos);
  CHECK(occurrences(svg, "class=\"threat-hard ") == scenario->zones.size());
  CHECK(occurrences(svg, "class=\"threat-danger ") == scenario->zones.size());
  CHECK(occurrences(svg, "class=\"path\"") == 2);
  CHECK(points_of(svg, "path") == 2);
  CHECK(svg.find("straight &lt;line&gt;") != std::string::npos);
  CHECK(svg.find("paths &amp; threats") != std::string::npos);
  CHECK(svg.size() < 1'500'000);
  CHECK(renders(dir, svg, "top-view"));

  SUBCASE("without terrain and threats") {
    const Scenario bare = small_scenario();
    const std::string plain = top_view_svg("bare", bare, {});
    CHECK(plain.find("class=\"relief\"") == std::string::npos);
    CHECK(plain.find("class=\"threat-") == std::string::npos);
    CHECK(no_non_finite(plain));
    CHECK(renders(dir, plain, "top-view-bare"));
  }
}

TEST_CASE("svg: convergence leaves gaps for non-finite values and handles no data") {
  TempDir dir;
  const double inf = std::numeric_limits<double>::infinity();
  const std::string svg = convergence_svg(
      "Z", {Series{"a", {inf, inf, 30, 20, std::nan(""), 10}}, Series{"b", {500, 400, 300}}});
  CHECK(no_non_finite(svg));
  CHECK(occurrences(svg, "class=\"history\"") == 2);  // a: one stretch of two, then a dot
  CHECK(svg.find("log scale") != std::string::npos);  // 10 .. 500 spreads over a factor 50
  CHECK(renders(dir, svg, "convergence"));
  const std::string empty = convergence_svg("nothing", {Series{"a", {}}});
  CHECK(no_non_finite(empty));
  CHECK(empty.find("no history") != std::string::npos);
  CHECK(renders(dir, empty, "convergence-empty"));
}
