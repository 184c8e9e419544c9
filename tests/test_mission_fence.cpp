// The threats in a QGroundControl plan's geoFence: one exclusion circle per threat, of its hard
// radius, centred where the mission's own geo frame puts the threat; checked by converting the
// written latitudes and longitudes back with GeographicLib, independently of the writer.
#include <doctest/doctest.h>

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

#include "cli_runner.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/mission/geo_frame.hpp"
#include "sprout/mission/mission.hpp"
#include "sprout/mission/mission_formats.hpp"
#include "sprout/mission/threat_fence.hpp"

using namespace sprout;
using test::json;

namespace {

constexpr double kOriginLat = -10.509, kOriginLon = 105.6096, kOriginAlt = 12;

// A sphere, a cylinder with a floor and ceiling, and an endless cylinder, away from the origin so
// that the tangent plane's curvature shows.
Scenario fenced_scenario() {
  json doc = {
      {"bounds", {{"x", {0, 2000}}, {"y", {0, 1500}}, {"z", {0, 400}}}},
      {"start", {100, 100, 300}},
      {"target", {1900, 1400, 250}},
      {"altitude", {{"min", 0}, {"max", 400}}},
      {"threats",
       {{{"center", {800, 700, 280}}, {"radius", 40}},
        {{"shape", "cylinder"},
         {"center", {1500, 300}},
         {"radius", 25},
         {"z_min", 100},
         {"z_max", 350}},
        {{"shape", "cylinder"}, {"center", {400, 1200}}, {"radius", 30}, {"hard_radius", 70}}}},
      {"geo",
       {{"origin_lat", kOriginLat}, {"origin_lon", kOriginLon}, {"origin_alt_amsl", kOriginAlt}}}};
  return parse_scenario(doc, ".");
}

}  // namespace

TEST_CASE("mission fence: every threat is an exclusion circle of its hard radius in the .plan") {
  const Scenario s = fenced_scenario();
  REQUIRE(s.zones.size() == 3);
  const Mission m = make_mission(s, {s.start, s.target}, AltitudeFrame::relative);
  const json plan = json::parse(qgc_plan_text(m));
  const json& fence = plan.at("geoFence");
  CHECK(fence.at("version") == 2);
  CHECK(fence.at("polygons") == json::array());  // scenarios have no polygon threats
  const json& circles = fence.at("circles");
  REQUIRE(circles.size() == s.zones.size());

  const auto frame = make_geo_frame(s.geo);
  const GeographicLib::LocalCartesian independent(kOriginLat, kOriginLon, kOriginAlt);
  for (std::size_t o = 0; o < s.zones.size(); ++o) {
    CAPTURE(o);
    const json& c = circles[o];
    CHECK(c.at("inclusion") == false);
    CHECK(c.at("version") == 1);
    // Radii carry 3 decimals, as altitudes do.
    CHECK(std::fabs(c.at("circle").at("radius").get<double>() - s.zones[o].radii.hard) <= 5e-4);
    const Vec3 anchor = fence_anchor(s, s.zones[o]);
    CHECK(anchor.x() == s.zones[o].center.x());
    CHECK(anchor.y() == s.zones[o].center.y());

    // The frame's own conversion goes back to the threat's map position to a micrometre.
    const GeoPoint g = frame->to_geodetic(anchor);
    double x = 0, y = 0, z = 0;
    independent.Forward(g.lat_deg, g.lon_deg, g.alt_amsl, x, y, z);
    CHECK(std::hypot(x - anchor.x(), y - anchor.y()) < 1e-6);
    CHECK(std::fabs(z - anchor.z()) < 1e-6);

    // The file holds that conversion to its 8 decimals (half a unit of 1e-8 degrees) ...
    const double lat = c.at("circle").at("center")[0], lon = c.at("circle").at("center")[1];
    CHECK(std::fabs(lat - g.lat_deg) <= 0.5e-8 + 1e-12);
    CHECK(std::fabs(lon - g.lon_deg) <= 0.5e-8 + 1e-12);
    // ... so read back it lands within that rounding (0.56 mm a side) of the threat's axis.
    independent.Forward(lat, lon, g.alt_amsl, x, y, z);
    CHECK(std::hypot(x - anchor.x(), y - anchor.y()) < 1e-3);
  }
  // The cylinder with a floor and a ceiling is anchored halfway up them; the endless one halfway
  // up the box.
  CHECK(fence_anchor(s, s.zones[1]).z() == doctest::Approx(225));
  CHECK(fence_anchor(s, s.zones[2]).z() == doctest::Approx(200));
  CHECK(circles[2].at("circle").at("radius").get<double>() == doctest::Approx(70));
}

TEST_CASE("mission fence: a scenario without threats writes an empty fence, as before") {
  Scenario s = fenced_scenario();
  s.zones.clear();
  const Mission m = make_mission(s, {s.start, s.target}, AltitudeFrame::amsl);
  const json fence = json::parse(qgc_plan_text(m)).at("geoFence");
  CHECK(fence == json{{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}});
}

TEST_CASE("mission fence: sprout plan writes the paper threats into the .plan file") {
  test::TempDir dir;
  const std::string plan = dir.file("m.plan").string();
  const test::Run r = test::run_sprout(
      dir, "plan " + test::quoted(SPROUT_SOURCE_DIR "/examples/scenarios/paper-geo.json") +
               " --iterations 20 --refine none -q --out " +
               test::quoted(dir.file("r.json").string()) + " --plan " + test::quoted(plan));
  test::check_clean(r);
  REQUIRE(r.code == 0);
  const json circles = test::parse_json(test::read_text(plan)).at("geoFence").at("circles");
  CHECK(circles.size() == 4);
  CHECK(test::parse_json(test::read_text(dir.file("r.json"))).at("mission").at("fence_circles") ==
        4);
}

TEST_CASE("mission fence: a leg over a threat crosses its circle on the map, one beside it not") {
  const Scenario s = test::small_scenario(test::one_sphere());  // hard radius 1 at (0, 0, 50)
  CHECK(fence_crossings(s, {{-20, 3, 50}, {20, 3, 50}}) == 0);  // 3 m beside it
  CHECK(fence_crossings(s, {{-20, 0, 80}, {20, 0, 80}}) == 1);  // 29 m over it
  CHECK(fence_crossings(s, {{-20, 0, 80}, {0, 0.5, 80}, {20, 0, 80}}) == 2);
}
