// GPX and GeoJSON path files for `sprout eval` on a scenario with "geo": read with the frame the
// mission files are written with, so a plan's --geojson reads back as the same path; their errors.
#include <doctest/doctest.h>

#include <GeographicLib/LocalCartesian.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "input_error_checks.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/mission/geo_frame.hpp"

using namespace sprout::test;

namespace {

// paper-geo's origin (examples/scenarios/paper-geo.json).
constexpr double kGeoLat = -10.509, kGeoLon = 105.6096, kGeoAlt = 0;

std::string paper_geo_file() {
  return quoted(SPROUT_SOURCE_DIR "/examples/scenarios/paper-geo.json");
}

std::string file_arg(const TempDir& dir, const std::string& name) {
  return quoted(dir.file(name).string());
}

std::unique_ptr<sprout::GeoFrame> origin_frame() {
  sprout::GeoSpec spec;
  spec.source = sprout::GeoSource::origin;
  spec.origin = {kGeoLat, kGeoLon, kGeoAlt};
  return sprout::make_geo_frame(spec);
}

// A GPX of the points (local x, y, z) converted with GeographicLib directly, not through sprout.
std::string gpx_of(const json& path, bool route) {
  const GeographicLib::LocalCartesian frame(kGeoLat, kGeoLon, kGeoAlt);
  std::string text =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<gpx version=\"1.1\" creator=\"test\" "
      "xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
      "  <wpt lat=\"-10.5\" lon=\"105.6\"><name>a waypoint, not the path</name></wpt>\n";
  text += route ? "  <rte><name>r</name>\n" : "  <trk><name>t</name><trkseg>\n";
  for (const auto& p : path) {
    double lat = 0, lon = 0, h = 0;
    frame.Reverse(p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), lat, lon, h);
    char line[256];
    std::snprintf(line, sizeof line, "    <%s lat=\"%.17g\" lon=\"%.17g\"><ele>%.17g</ele></%s>\n",
                  route ? "rtept" : "trkpt", lat, lon, h, route ? "rtept" : "trkpt");
    text += line;
  }
  text += route ? "  </rte>\n" : "  </trkseg></trk>\n";
  return text + "</gpx>\n";
}

double total_of(const std::string& json_text) {
  return parse_json(json_text).at("cost").at("total").get<double>();
}

// parse_path_text must refuse the text with an InputError("path", ...) holding every word.
void check_geo_refused(const std::string& text, const std::string& name,
                       const std::vector<std::string>& words) {
  const auto frame = origin_frame();
  std::vector<std::string> expected = words;
  expected.insert(expected.begin(), name);
  check_input_error([&] { sprout::parse_path_text(text, name, nullptr, frame.get()); }, "path",
                    expected);
}

const char* kGpxHead = "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\">\n";

}  // namespace

TEST_CASE("path geo: a plan's --geojson read back by eval scores the same Z") {
  TempDir dir;
  const Run r = run_sprout(dir, "plan " + paper_geo_file() + " --iterations 30 --seed 3 --thin 0 " +
                                    "--out " + file_arg(dir, "r.json") + " --geojson " +
                                    file_arg(dir, "p.geojson") + " -q");
  check_clean(r);
  REQUIRE(r.code == 0);
  const json result = parse_json(read_text(dir.file("r.json")));
  const json& path = result.at("path");
  const json geojson = parse_json(read_text(dir.file("p.geojson")));
  const json& coordinates = geojson.at("features")[0].at("geometry").at("coordinates");
  // --thin 0 keeps every waypoint not exactly on a leg: a planned path has none.
  REQUIRE(coordinates.size() == path.size());
  // The file's positions, converted back with GeographicLib itself, are the plan's points.
  const GeographicLib::LocalCartesian frame(kGeoLat, kGeoLon, kGeoAlt);
  for (std::size_t i = 0; i < path.size(); ++i) {
    double x = 0, y = 0, z = 0;
    frame.Forward(coordinates[i][1].get<double>(), coordinates[i][0].get<double>(),
                  coordinates[i][2].get<double>(), x, y, z);
    CAPTURE(i);
    CHECK(std::fabs(x - path[i][0].get<double>()) < 1e-6);
    CHECK(std::fabs(y - path[i][1].get<double>()) < 1e-6);
    CHECK(std::fabs(z - path[i][2].get<double>()) < 1e-6);
  }
  const Run e =
      run_sprout(dir, "eval " + paper_geo_file() + " --path " + file_arg(dir, "p.geojson"));
  check_clean(e);
  REQUIRE(e.code == 0);
  const double z = result.at("cost").at("total").get<double>();
  CHECK(total_of(e.out) == doctest::Approx(z).epsilon(1e-9));
  CHECK(parse_json(e.out).at("waypoints") == path.size());

  {  // A GPX track and a GPX route of the same points score the same Z.
    for (const bool route : {false, true}) {
      CAPTURE(route);
      dir.write("p.gpx", gpx_of(path, route));
      const Run g =
          run_sprout(dir, "eval " + paper_geo_file() + " --path " + file_arg(dir, "p.gpx"));
      check_clean(g);
      REQUIRE(g.code == 0);
      CHECK(total_of(g.out) == doctest::Approx(z).epsilon(1e-9));
      CHECK(contains(g.err, "note: ignored 1 GPX waypoint"));
    }
  }
  {  // Told apart by content: GeoJSON saved as .json, GPX saved as .xml.
    dir.write("p.json", read_text(dir.file("p.geojson")));
    dir.write("p.xml", gpx_of(path, false));
    for (const char* name : {"p.json", "p.xml"}) {
      CAPTURE(name);
      const Run g = run_sprout(dir, "eval " + paper_geo_file() + " --path " + file_arg(dir, name));
      REQUIRE(g.code == 0);
      CHECK(total_of(g.out) == doctest::Approx(z).epsilon(1e-9));
    }
  }
  {  // A scenario without geo refuses them, and writes nothing.
    dir.write("p.gpx", gpx_of(path, false));
    for (const std::string name : {"p.gpx", "p.geojson"}) {
      CAPTURE(name);
      const Run g = run_sprout(
          dir, "eval paper --path " + file_arg(dir, name) + " --out " + file_arg(dir, "e.json"));
      check_clean(g);
      check_bad_input(g, {name, name == "p.gpx" ? "a GPX path" : "a GeoJSON path",
                          "needs the scenario's \"geo\""});
      check_no_output_file(dir, "e.json");
    }
  }
}

TEST_CASE("path geo: the GPX reader takes one track segment or route, with lat, lon and ele") {
  const std::string pt = "<trkpt lat=\"-10.5\" lon=\"105.6\"><ele>300</ele></trkpt>\n";
  const std::string two = pt + "<trkpt lat=\"-10.4\" lon=\"105.7\"><ele>250</ele></trkpt>\n";
  const auto frame = origin_frame();
  const auto path = sprout::parse_path_text(
      std::string(kGpxHead) + "<trk><trkseg>\n" + two + "</trkseg></trk></gpx>", "a.gpx", nullptr,
      frame.get());
  REQUIRE(path.size() == 2);
  const GeographicLib::LocalCartesian reference(kGeoLat, kGeoLon, kGeoAlt);
  double x = 0, y = 0, z = 0;
  reference.Forward(-10.4, 105.7, 250, x, y, z);
  CHECK(path[1].x() == doctest::Approx(x));
  CHECK(path[1].y() == doctest::Approx(y));
  CHECK(path[1].z() == doctest::Approx(z));
  // A namespace prefix names the same elements.
  const auto prefixed = sprout::parse_path_text(
      "<g:gpx xmlns:g=\"http://www.topografix.com/GPX/1/1\"><g:rte>"
      "<g:rtept lat=\"1\" lon=\"2\"><g:ele>3</g:ele></g:rtept>"
      "<g:rtept lat=\"1.001\" lon=\"2\"><g:ele>4</g:ele></g:rtept></g:rte></g:gpx>",
      "prefixed.gpx", nullptr, frame.get());
  CHECK(prefixed.size() == 2);

  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>\n" + pt + "</trk></gpx>", "bad.gpx",
                    {"line 5", "not well-formed", "mismatched tag"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>" + two + "</trkseg>\n<trkseg>" + two +
                        "</trkseg></trk></gpx>",
                    "two.gpx", {"line 6", "second track segment or route", "exactly one"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>" + two + "</trkseg></trk>\n<rte>" + two +
                        "</rte></gpx>",
                    "mixed.gpx", {"line 6", "<rte>", "exactly one"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>\n" + pt +
                        "<trkpt lat=\"1\" lon=\"2\"></trkpt></trkseg></trk></gpx>",
                    "noele.gpx", {"line 5", "<trkpt> has no <ele>"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>\n" + pt +
                        "<trkpt lat=\"abc\" lon=\"2\"><ele>1</ele></trkpt></trkseg></trk></gpx>",
                    "nan.gpx", {"line 5", "lat 'abc' is not a finite number"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>\n" + pt +
                        "<trkpt lon=\"2\"><ele>1</ele></trkpt></trkseg></trk></gpx>",
                    "nolat.gpx", {"line 5", "has no lat attribute"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>\n" + pt +
                        "<trkpt lat=\"91\" lon=\"2\"><ele>1</ele></trkpt></trkseg></trk></gpx>",
                    "far.gpx", {"line 5", "lat 91 is outside [-90, 90]"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>\n" + pt +
                        "<trkpt lat=\"1\" lon=\"2\"><ele>high</ele></trkpt></trkseg></trk></gpx>",
                    "ele.gpx", {"line 5", "<ele> 'high' is not a finite number"});
  check_geo_refused(std::string(kGpxHead) + "<wpt lat=\"1\" lon=\"2\"/></gpx>", "wpt.gpx",
                    {"no track segment", "or route"});
  check_geo_refused("<kml><trk/></kml>", "root.gpx", {"line 1", "root element is <kml>"});
  check_geo_refused("<?xml version=\"1.0\"?>\n<!DOCTYPE gpx [<!ENTITY a \"aaaa\">]><gpx/>",
                    "dtd.gpx", {"line 2", "DOCTYPE"});
  check_geo_refused("x,y,z\n1,2,3\n", "csv.gpx", {"line 1", "not well-formed"});
  check_geo_refused("", "empty.gpx", {"not well-formed"});
  check_geo_refused(std::string(kGpxHead) + "<trk><trkseg>\n" + pt + "</trkseg></trk></gpx>",
                    "one.gpx", {"at least 2 points"});
}

TEST_CASE("path geo: the GeoJSON reader takes exactly one LineString of [lon, lat, alt]") {
  const std::string line =
      R"({"type": "LineString", "coordinates": [[105.6, -10.5, 300], [105.7, -10.4, 250]]})";
  const auto frame = origin_frame();
  std::vector<std::string> notes;
  for (const std::string& text :
       {line, R"({"type": "Feature", "properties": {}, "geometry": )" + line + "}",
        R"({"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type":
            "Point", "coordinates": [1, 2, 3]}}, {"type": "Feature", "geometry": )" +
            line + "}]}"}) {
    CAPTURE(text);
    const auto path = sprout::parse_path_text(text, "a.geojson", &notes, frame.get());
    REQUIRE(path.size() == 2);
    const GeographicLib::LocalCartesian reference(kGeoLat, kGeoLon, kGeoAlt);
    double x = 0, y = 0, z = 0;
    reference.Forward(-10.5, 105.6, 300, x, y, z);
    CHECK(path[0].x() == doctest::Approx(x));
    CHECK(path[0].y() == doctest::Approx(y));
    CHECK(path[0].z() == doctest::Approx(z));
  }
  REQUIRE(notes.size() == 1);  // the Point beside the LineString
  CHECK(contains(notes[0], "a Point at features[0].geometry"));

  check_geo_refused(R"({"type": "FeatureCollection", "features": [{"type": "Feature",
      "geometry": )" + line +
                        R"(}, {"type": "Feature", "geometry": )" + line + "}]}",
                    "two.geojson", {"2 LineStrings", "features[1].geometry", "exactly one"});
  check_geo_refused(R"({"type": "Point", "coordinates": [1, 2, 3]})", "point.geojson",
                    {"no LineString", "a Point"});
  check_geo_refused(R"({"type": "LineString", "coordinates": [[105.6, -10.5], [105.7, -10.4]]})",
                    "flat.geojson", {"coordinates[0]", "[lon, lat, alt]", "2 values"});
  check_geo_refused(R"({"type": "LineString", "coordinates": [[105.6, -10.5, 1], [1, 95, 1]]})",
                    "far.geojson", {"coordinates[1]", "latitude within [-90, 90]"});
  check_geo_refused(R"({"type": "LineString", "coordinates": [[105.6, -10.5, 1], [1, "a", 1]]})",
                    "str.geojson", {"coordinates[1]", "finite numbers"});
  check_geo_refused(R"({"type": "FeatureCollection", "features": {}})", "fc.geojson",
                    {"\"features\" array"});
  check_geo_refused(R"({"type": "FeatureCollection", "features": [3]})", "item.geojson",
                    {"features[0]", "\"type\""});
  check_geo_refused(R"({"type": "LineString", "crs": {"type": "name", "properties": {"name":
      "EPSG:32748"}}, "coordinates": []})",
                    "crs.geojson", {"crs", "WGS 84"});
  check_geo_refused(R"({"path": [[0, 0, 0], [1, 1, 1]]})", "path.geojson", {"not GeoJSON"});
  check_geo_refused("{\"type\": \"LineString\",", "cut.geojson", {"not valid JSON"});
  // A "crs" naming WGS 84 longitude, latitude, as QGIS writes, is read.
  CHECK(sprout::parse_path_text(R"({"type": "LineString", "crs": {"type": "name", "properties":
      {"name": "urn:ogc:def:crs:OGC:1.3:CRS84"}}, "coordinates": [[1, 2, 3], [1, 2.001, 3]]})",
                                "qgis.geojson", nullptr, frame.get())
            .size() == 2);
}

TEST_CASE("path geo: a malformed GPX given to eval is one error line, exit 2, no file") {
  TempDir dir;
  dir.write("bad.gpx", std::string(kGpxHead) + "<trk><trkseg>\n<trkpt lat=\"1\" lon=\"x\">" +
                           "<ele>1</ele></trkpt></trkseg></trk></gpx>\n");
  const Run r = run_sprout(dir, "eval " + paper_geo_file() + " --path " + file_arg(dir, "bad.gpx") +
                                    " --out " + file_arg(dir, "e.json") + " --geojson " +
                                    file_arg(dir, "e.geojson"));
  check_clean(r);
  check_bad_input(r, {"bad.gpx", "line 4", "lon 'x' is not a finite number"});
  check_no_output_file(dir, "e.json");
  check_no_output_file(dir, "e.geojson");
}

// A file cut short anywhere (a download that broke off, an editor's crash) is read or refused
// with an InputError, never another exception or a crash.
TEST_CASE("path geo: every prefix of a GPX and a GeoJSON file is read or cleanly refused") {
  const auto frame = origin_frame();
  const std::string gpx = std::string(kGpxHead) +
                          "<trk><name>a &amp; b</name><trkseg>\n"
                          "<trkpt lat=\"-10.5\" lon=\"105.6\"><ele>300</ele></trkpt>\n"
                          "<trkpt lat=\"-10.4\" lon=\"105.7\"><ele>2.5e2</ele></trkpt>\n"
                          "</trkseg></trk></gpx>\n";
  const std::string geojson =
      R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
          "geometry": {"type": "LineString", "coordinates": [[105.6, -10.5, 300],
          [105.7, -10.4, 250]]}}]})";
  for (const auto& [text, name] : {std::pair<std::string, std::string>{gpx, "cut.gpx"},
                                   std::pair<std::string, std::string>{geojson, "cut.geojson"}}) {
    std::size_t read = 0;
    for (std::size_t n = 0; n <= text.size(); ++n) {
      try {
        if (sprout::parse_path_text(text.substr(0, n), name, nullptr, frame.get()).size() == 2) {
          ++read;
        }
      } catch (const sprout::InputError&) {
        // refused, as it should be when cut
      } catch (const std::exception& e) {
        FAIL_CHECK("a prefix of " << n << " bytes threw a non-InputError: " << e.what());
      }
    }
    CHECK(read >= 1);  // the whole file (and a cut in its trailing white space)
  }
}
