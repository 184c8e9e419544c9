// Bad-input catalogue, DEM terrain: missing, empty, truncated, non-raster or too small files, and
// DEMs that do not cover the bounds. DEMs are written with GDAL at test time.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "bad_input.hpp"
#include "dem_fixtures.hpp"

namespace {

using nlohmann::json;
using sprout::test::check_refused_by_every_command;
using sprout::test::GeoTiffSpec;
using sprout::test::TempDir;
using sprout::test::write_geotiff;

// The paper's scenario (default box [0, 1045] x [0, 879]) over the DEM `file`; `extra` adds to or
// overrides the terrain spec.
std::string over_dem(const std::filesystem::path& file, const json& extra = {{"cell_size", 1}}) {
  json terrain = {{"type", "dem"}, {"file", file.string()}};
  terrain.update(extra);
  return json{{"terrain", terrain}}.dump();
}

// A rows x cols GeoTIFF of flat `height`, in file order (no georeference).
std::filesystem::path flat_tiff(const TempDir& dir, const std::string& name, int cols, int rows,
                                float height = 10) {
  const auto path = dir.file(name);
  GeoTiffSpec spec;
  spec.cols = cols;
  spec.rows = rows;
  spec.value = height;
  write_geotiff(path, spec);
  return path;
}

struct DemCase {
  std::string what;
  std::string scenario;
  std::vector<std::string> words;
};

}  // namespace

TEST_CASE("bad input: DEM files that cannot be read") {
  TempDir dir;
  const auto whole = flat_tiff(dir, "whole.tif", 64, 64);  // 16 KiB of pixels
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  REQUIRE(bytes.size() > 16384);
  std::filesystem::create_directory(dir.file("folder.tif"));

  const std::vector<DemCase> table = {
      {"a missing DEM", over_dem(dir.file("nowhere.tif")), {"terrain.file", "does not exist"}},
      {"an empty DEM", over_dem(dir.write("empty.tif", "")), {"terrain.file", "is empty"}},
      // Whichever part GDAL misses first (pixels or directory), the message names the file.
      {"a truncated GeoTIFF",
       over_dem(dir.write("half.tif", bytes.substr(0, bytes.size() / 2))),
       {"terrain.file", "half.tif"}},
      {"a text file as DEM",
       over_dem(dir.write("notes.tif", "not a raster\n")),
       {"terrain.file", "not a raster"}},
      {"a directory as DEM", over_dem(dir.file("folder.tif")), {"terrain.file", "folder.tif"}},
      {"a raster of one row",
       over_dem(flat_tiff(dir, "row.tif", 5, 1)),
       {"terrain.file", "at least 2 x 2"}},
      // A VRT declares its size without holding pixels: 20000 x 10000 costs nothing to write.
      {"a DEM of 200 million pixels",
       over_dem(dir.write("huge.vrt",
                          "<VRTDataset rasterXSize=\"20000\" rasterYSize=\"10000\">\n"
                          "  <VRTRasterBand dataType=\"Float32\" band=\"1\"/>\n"
                          "</VRTDataset>\n")),
       {"terrain.file", "limit of 100 million pixels"}},
  };
  for (const auto& c : table) {
    check_refused_by_every_command(dir, c.what, dir.write("scenario.json", c.scenario), c.words);
  }
}

TEST_CASE("bad input: DEMs that do not cover the bounds or cannot be placed") {
  TempDir dir;
  GeoTiffSpec utm;  // 5 x 4 pixels of 30 m, north up, in UTM zone 48N (metres)
  utm.cols = 5;
  utm.rows = 4;
  utm.value = 10;
  utm.transform = std::array<double, 6>{500000, 30, 0, 4000000, 0, -30};
  utm.epsg = 32648;
  write_geotiff(dir.file("utm.tif"), utm);
  GeoTiffSpec wgs84 = utm;
  wgs84.transform = std::array<double, 6>{105, 0.001, 0, -10, 0, -0.001};
  wgs84.epsg = 4326;
  write_geotiff(dir.file("wgs84.tif"), wgs84);
  // 11 x 10 nodes 94 m apart cover [0, 940] x [0, 846]: 105 m short of x = 1045, more than a cell.
  const auto short_grid = flat_tiff(dir, "short.tif", 11, 10);

  const std::vector<DemCase> table = {
      {"a 3 x 3 m DEM under a 1045 x 879 m box",
       over_dem(flat_tiff(dir, "tiny.tif", 3, 3)),
       {"terrain.file", "tiny.tif", "less than the bounds"}},
      {"a DEM more than one cell short",
       over_dem(short_grid, {{"cell_size", 94}}),
       {"terrain.file", "short.tif", "less than the bounds", "one cell"}},
      {"a georeferenced DEM far from the bounds",
       over_dem(dir.file("utm.tif"), json::object()),
       {"terrain.file", "utm.tif", "less than the bounds"}},
      {"a DEM in degrees, without cell_size",
       over_dem(dir.file("wgs84.tif"), json::object()),
       {"terrain.cell_size", "geographic"}},
      {"an origin without cell_size",
       over_dem(dir.file("utm.tif"), {{"origin", {0, 0}}}),
       {"terrain.origin", "cell_size"}},
  };
  for (const auto& c : table) {
    check_refused_by_every_command(dir, c.what, dir.write("scenario.json", c.scenario), c.words);
  }
}

TEST_CASE("bad input: an endpoint under a DEM's terrain") {
  TempDir dir;
  // 4 x 4 nodes 400 m apart, 500 m high everywhere: the target at 505 m is less than the safe
  // radius (10 m) above it.
  const auto plateau = flat_tiff(dir, "plateau.tif", 4, 4, 500);
  const json scenario = {
      {"bounds", {{"z", {0, 1000}}}},
      {"altitude", {{"min", 0}, {"max", 1000}}},
      {"start", {100, 100, 600}},
      {"target", {850, 750, 505}},
      {"terrain", {{"type", "dem"}, {"file", plateau.string()}, {"cell_size", 400}}}};
  check_refused_by_every_command(dir, "target under a DEM's terrain",
                                 dir.write("scenario.json", scenario.dump()),
                                 {"target", "below the terrain"});
}

TEST_CASE("DEM coverage: up to one cell short of the bounds is accepted") {
  TempDir dir;
  // 12 x 10 nodes 95 m apart cover [0, 1045] x [0, 855]: 24 m short of y = 879, under one cell.
  const auto grid = flat_tiff(dir, "grid.tif", 12, 10);
  const auto file = dir.write("scenario.json", over_dem(grid, {{"cell_size", 95}}));
  const auto r = sprout::test::run_sprout(dir, "validate " + sprout::test::quoted(file.string()));
  sprout::test::check_clean(r);
  CAPTURE(r.err);
  CHECK(r.code == 0);
  CHECK(sprout::test::contains(r.out, "is valid"));
  // Exactly one cell short (11 x 10 nodes 95 m apart reach x = 950) is still accepted.
  const auto edge = flat_tiff(dir, "edge.tif", 11, 10);
  const auto edge_file = dir.write("edge.json", over_dem(edge, {{"cell_size", 95}}));
  CHECK(
      sprout::test::run_sprout(dir, "validate " + sprout::test::quoted(edge_file.string())).code ==
      0);
}

TEST_CASE("DEM coverage: the shared DEM under examples/scenarios/paper-dem.json stays valid") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  // 1045 x 879 pixels one metre apart cover [0, 1044] x [0, 878] of the [0, 1045] x [0, 879] box.
  TempDir dir;
  const auto example =
      std::filesystem::path(SPROUT_SOURCE_DIR) / "examples" / "scenarios" / "paper-dem.json";
  const auto r =
      sprout::test::run_sprout(dir, "validate " + sprout::test::quoted(example.string()));
  sprout::test::check_clean(r);
  CAPTURE(r.err);
  CHECK(r.code == 0);
  CHECK(sprout::test::contains(r.out, "1045 x 879 nodes"));
}
