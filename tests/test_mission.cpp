// Mission files from a path: the geographic conversion (GeographicLib, or the DEM's CRS through
// GDAL) and the three formats a ground station reads.
#include <doctest/doctest.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <sstream>

#include "cli_runner.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/mission/geo_frame.hpp"
#include "sprout/mission/mission.hpp"
#include "sprout/mission/mission_formats.hpp"

using namespace sprout;
using test::json;

namespace {

constexpr double kMetresPerDegreeLat = 110574.0;  // near 10 degrees of latitude

Scenario geo_scenario(const json& geo) {
  json doc = {{"bounds", {{"x", {-100, 100}}, {"y", {-100, 100}}, {"z", {0, 100}}}},
              {"start", {-20, 3, 50}},
              {"target", {20, 3, 50}},
              {"altitude", {{"min", 0}, {"max", 100}}},
              {"threats", json::array()},
              {"geo", geo}};
  return parse_scenario(doc, ".");
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, sep);) fields.push_back(f);
  return fields;
}

}  // namespace

TEST_CASE("mission: the local frame is placed at the origin, x east, y north, z up") {
  const Scenario s =
      geo_scenario({{"origin_lat", -10.5}, {"origin_lon", 105.6}, {"origin_alt_amsl", 20}});
  const Waypoints points = {{0, 0, 0}, {0, 100, 0}, {100, 0, 50}};
  const Mission m = make_mission(s, points, AltitudeFrame::relative);
  REQUIRE(m.waypoints.size() == 3);
  CHECK(m.waypoints[0].lat_deg == doctest::Approx(-10.5).epsilon(1e-12));
  CHECK(m.waypoints[0].lon_deg == doctest::Approx(105.6).epsilon(1e-12));
  CHECK(m.waypoints[0].alt_amsl == doctest::Approx(20).epsilon(1e-9));
  // 100 m north is about 100 / 110574 degrees of latitude, and no longitude.
  CHECK((m.waypoints[1].lat_deg + 10.5) * kMetresPerDegreeLat ==
        doctest::Approx(100).epsilon(2e-3));
  CHECK(m.waypoints[1].lon_deg == doctest::Approx(105.6).epsilon(1e-12));
  // 100 m east: longitude grows, latitude stays; 50 m up is 50 m higher.
  CHECK(m.waypoints[2].lon_deg > 105.6);
  CHECK(m.waypoints[2].lat_deg == doctest::Approx(-10.5).epsilon(1e-9));
  CHECK(m.waypoints[2].alt_amsl == doctest::Approx(70).epsilon(1e-4));
  // Home is the ground under the start: z = 0 without terrain.
  CHECK(m.home.alt_amsl == doctest::Approx(20).epsilon(1e-9));
  CHECK(m.item_altitude(m.waypoints[2]) == doctest::Approx(50).epsilon(1e-4));
}

TEST_CASE("mission: exporting without a georeference, or with a bad one, names the field") {
  const Scenario plain = test::small_scenario();
  try {
    make_mission(plain, straight_path(plain, 3), AltitudeFrame::amsl);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(e.field() == "geo");
  }
  for (const auto& [geo_field, field] : std::vector<std::pair<json, std::string>>{
           {{{"origin_lat", 91}, {"origin_lon", 0}, {"origin_alt_amsl", 0}}, "geo.origin_lat"},
           {{{"origin_lat", 0}, {"origin_lon", 181}, {"origin_alt_amsl", 0}}, "geo.origin_lon"},
           {{{"origin_lat", 0}, {"origin_lon", 0}}, "geo.origin_alt_amsl"},
           {{{"origin_lat", 0}, {"origin_lon", 0}, {"origin_alt_amsl", 0}, {"datum", 1}},
            "geo.datum"},
           {"moon", "geo"},
           {"dem", "geo"},  // this scenario has no DEM
           {42, "geo"}}) {
    const json geo = geo_field;  // a copy: clang cannot capture a structured binding (CAPTURE)
    CAPTURE(geo.dump());
    try {
      geo_scenario(geo);
      FAIL("expected an InputError");
    } catch (const InputError& e) {
      CHECK(e.field() == field);
    }
  }
}

TEST_CASE("mission: the three formats carry the same waypoints, finite and in order") {
  const Scenario s =
      geo_scenario({{"origin_lat", 47.4}, {"origin_lon", 8.5}, {"origin_alt_amsl", 400}});
  const Waypoints points = {{-20, 3, 50}, {0, 30, 60}, {20, 3, 50}};
  for (AltitudeFrame frame : {AltitudeFrame::relative, AltitudeFrame::amsl}) {
    const Mission m = make_mission(s, points, frame);
    const int frame_number = frame == AltitudeFrame::amsl ? 0 : 3;

    const json plan = json::parse(qgc_plan_text(m));
    CHECK(plan.at("fileType") == "Plan");
    CHECK(plan.at("version") == 1);
    const json& mission = plan.at("mission");
    CHECK(mission.at("version") == 2);
    CHECK(mission.at("plannedHomePosition").size() == 3);
    const json& items = mission.at("items");
    REQUIRE(items.size() == 3);
    CHECK(items[0].at("command") == 22);  // take-off to the start
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) CHECK(items[i].at("command") == 16);
      CHECK(items[i].at("frame") == frame_number);
      CHECK(items[i].at("doJumpId") == i + 1);
      const json& p = items[i].at("params");
      REQUIRE(p.size() == 7);
      CHECK(p[4].get<double>() == doctest::Approx(m.waypoints[i].lat_deg).epsilon(1e-9));
      CHECK(p[5].get<double>() == doctest::Approx(m.waypoints[i].lon_deg).epsilon(1e-9));
      CHECK(p[6].get<double>() == doctest::Approx(m.item_altitude(m.waypoints[i])).epsilon(1e-6));
    }
    CHECK(items[1].at("params")[6].get<double>() ==
          doctest::Approx(frame == AltitudeFrame::amsl ? 460 : 60).epsilon(1e-3));

    const auto lines = test::lines_of(qgc_wpl_text(m));
    REQUIRE(lines.size() == 1 + 1 + 3);  // header, home, take-off + 2 waypoints
    CHECK(lines[0] == "QGC WPL 110");
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const auto fields = split(lines[i], '\t');
      REQUIRE(fields.size() == 12);
      CHECK(std::stoi(fields[0]) == static_cast<int>(i - 1));
      CHECK(fields[1] == (i == 1 ? "1" : "0"));  // home is the current item
      CHECK(std::stoi(fields[2]) == (i == 1 ? 0 : frame_number));
      CHECK(std::stoi(fields[3]) == (i == 1 ? 16 : i == 2 ? 22 : 16));
      for (const auto& f : fields) CHECK(std::isfinite(std::stod(f)));
    }

    const json geojson = json::parse(geojson_text(m, "test"));
    const json& coordinates = geojson.at("features")[0].at("geometry").at("coordinates");
    REQUIRE(coordinates.size() == 3);
    CHECK(coordinates[0][0].get<double>() == doctest::Approx(m.waypoints[0].lon_deg));
    CHECK(coordinates[0][1].get<double>() == doctest::Approx(m.waypoints[0].lat_deg));
    CHECK(coordinates[1][2].get<double>() == doctest::Approx(460).epsilon(1e-3));
    for (const auto& text : {qgc_plan_text(m), qgc_wpl_text(m), geojson_text(m, "t")}) {
      CHECK_FALSE(test::contains(text, "nan"));
      CHECK_FALSE(test::contains(text, "inf"));
    }
  }
}

TEST_CASE("mission: \"geo\": \"dem\" converts through the DEM's own CRS") {
  // A flat 40 x 40 DEM of 5 m pixels in GDA94 / MGA zone 48 (the CRS of the team's DEM), its
  // south-west corner at (566710, 8838245). gdalinfo of ChrismasTerrain.tif puts that corner at
  // 105d36'34.76"E, 10d30'32.40"S.
  test::TempDir dir;
  const auto tif = dir.file("mga48.tif");
  GDALAllRegister();
  GDALDataset* dataset = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(
      tif.c_str(), 40, 40, 1, GDT_Float32, nullptr);
  REQUIRE(dataset != nullptr);
  double gt[6] = {566710, 5, 0, 8838445, 0, -5};
  dataset->SetGeoTransform(gt);
  OGRSpatialReference crs;
  REQUIRE(crs.importFromEPSG(28348) == OGRERR_NONE);
  dataset->SetSpatialRef(&crs);
  std::vector<float> heights(40 * 40, 10.0f);
  REQUIRE(dataset->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 40, 40, heights.data(), 40, 40,
                                              GDT_Float32, 0, 0, nullptr) == CE_None);
  GDALClose(dataset);

  const json doc = {
      {"bounds", {{"x", {566710, 566910}}, {"y", {8838245, 8838445}}, {"z", {0, 200}}}},
      {"start", {566730, 8838265, 100}},
      {"target", {566890, 8838425, 100}},
      {"altitude", {{"min", 50}, {"max", 200}}},
      {"threats", json::array()},
      {"terrain", {{"type", "dem"}, {"file", tif.string()}}},
      {"geo", "dem"}};
  const Scenario s = parse_scenario(doc, ".");
  const Mission m = make_mission(s, {s.start, s.target}, AltitudeFrame::amsl);
  const double corner_lon = 105 + 36 / 60.0 + 34.76 / 3600;
  const double corner_lat = -(10 + 30 / 60.0 + 32.40 / 3600);
  // The start is 20 m east and 20 m north of the corner.
  const double expected_lat = corner_lat + 20 / kMetresPerDegreeLat;
  const double expected_lon = corner_lon + 20 / (111320 * std::cos(10.5 * M_PI / 180));
  CHECK(m.waypoints[0].lat_deg == doctest::Approx(expected_lat).epsilon(3e-6));
  CHECK(m.waypoints[0].lon_deg == doctest::Approx(expected_lon).epsilon(3e-7));
  CHECK(m.waypoints[0].alt_amsl == doctest::Approx(100));
  CHECK(m.home.alt_amsl == doctest::Approx(10));  // the DEM under the start
  // Read back (a GeoJSON or GPX path, path_io.hpp): the inverse through the same CRS.
  const auto frame = make_geo_frame(s.geo);
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 back = frame->to_local(m.waypoints[i]);
    CAPTURE(i);
    CHECK((back - (i == 0 ? s.start : s.target)).norm() < 1e-6);
  }

  // The same DEM read in file order (cell_size) has no georeference to convert through.
  json file_order = doc;
  file_order["terrain"]["cell_size"] = 5;
  file_order["bounds"] = {{"x", {0, 195}}, {"y", {0, 195}}, {"z", {0, 200}}};
  file_order["start"] = {20, 20, 100};
  file_order["target"] = {180, 180, 100};
  CHECK_THROWS_WITH_AS(parse_scenario(file_order, "."), doctest::Contains("geo"), InputError);
}
