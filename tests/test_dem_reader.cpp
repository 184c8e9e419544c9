// read_dem: file-order and georeferenced placement, no-data, and every way a file can be wrong.
#include <doctest/doctest.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sprout/base/input_error.hpp"
#include "sprout/scenario/terrain_sources.hpp"
#include "test_support.hpp"

namespace {

using sprout::DemSpec;
using sprout::HeightField;
using GeoTransform = std::array<double, 6>;

// 3 columns x 4 rows. NODATA is positive on purpose, so that it is the no-data rule, not the
// negative rule, that zeroes cell (1, 1); cell (2, 2) is negative.
constexpr const char* kAsciiGrid =
    "ncols 3\n"
    "nrows 4\n"
    "xllcorner 1000\n"
    "yllcorner 2000\n"
    "cellsize 10\n"
    "NODATA_value 9999\n"
    "1 2 3\n"
    "4 9999 6\n"
    "7 8 -3.5\n"
    "10 11 12\n";
// The same heights as the file reads them, row 0 first, after the no-data and negative rules.
constexpr float kAsciiCleaned[4][3] = {{1, 2, 3}, {4, 0, 6}, {7, 8, 0}, {10, 11, 12}};

struct GeoTiff {
  int cols = 0, rows = 0;
  std::vector<float> values;  // row-major, file order
  std::optional<GeoTransform> geotransform;
  int epsg = 0;  // 0: no CRS
  std::optional<double> no_data;
};

void write_geotiff(const std::filesystem::path& path, const GeoTiff& tiff) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  REQUIRE(driver != nullptr);
  GDALDataset* dataset =
      driver->Create(path.c_str(), tiff.cols, tiff.rows, 1, GDT_Float32, nullptr);
  REQUIRE(dataset != nullptr);
  if (tiff.geotransform) {
    GeoTransform gt = *tiff.geotransform;
    REQUIRE(dataset->SetGeoTransform(gt.data()) == CE_None);
  }
  if (tiff.epsg != 0) {
    OGRSpatialReference crs;
    REQUIRE(crs.importFromEPSG(tiff.epsg) == OGRERR_NONE);
    REQUIRE(dataset->SetSpatialRef(&crs) == CE_None);
  }
  GDALRasterBand* band = dataset->GetRasterBand(1);
  if (tiff.no_data) REQUIRE(band->SetNoDataValue(*tiff.no_data) == CE_None);
  std::vector<float> values = tiff.values;
  REQUIRE(band->RasterIO(GF_Write, 0, 0, tiff.cols, tiff.rows, values.data(), tiff.cols, tiff.rows,
                         GDT_Float32, 0, 0, nullptr) == CE_None);
  GDALClose(dataset);
}

// 5 columns x 4 rows, file[r][c] = 100 + 10 r + c, so every cell tells where it came from.
GeoTiff utm_tiff(double pixel_height) {
  GeoTiff tiff;
  tiff.cols = 5;
  tiff.rows = 4;
  for (int r = 0; r < tiff.rows; ++r) {
    for (int c = 0; c < tiff.cols; ++c) tiff.values.push_back(static_cast<float>(100 + 10 * r + c));
  }
  tiff.geotransform = GeoTransform{500000, 30, 0, 4000000, 0, pixel_height};
  tiff.epsg = 32648;  // WGS 84 / UTM zone 48N, metres
  return tiff;
}

double file_value(int r, int c) {
  return 100 + 10 * r + c;
}

struct Refusal {
  std::string field, message;
};

// How read_dem refuses the spec; field "(accepted)" if it does not.
Refusal refusal(const DemSpec& spec) {
  try {
    sprout::read_dem(spec);
  } catch (const sprout::InputError& e) {
    return {e.field(), e.what()};
  }
  return {"(accepted)", ""};
}

void check_refused_as_file_problem(const std::filesystem::path& path, const std::string& why) {
  const Refusal r = refusal(DemSpec{path.string(), std::nullopt});
  CAPTURE(r.message);
  CHECK(r.field == "terrain.file");
  CHECK(r.message.find("terrain.file") != std::string::npos);
  CHECK(r.message.find(path.filename().string()) != std::string::npos);
  CHECK(r.message.find(why) != std::string::npos);
}

}  // namespace

TEST_CASE("dem reader: an ASCII grid with cell_size is placed in file order") {
  sprout::test::TempDir dir;
  const auto path = dir.write("grid.asc", kAsciiGrid);
  const HeightField f = sprout::read_dem(DemSpec{path.string(), 2.0, 5.0, 7.0});
  REQUIRE(f.rows() == 4);
  REQUIRE(f.cols() == 3);
  CHECK(f.cell_size() == 2.0);
  CHECK(f.origin_x() == 5.0);
  CHECK(f.origin_y() == 7.0);
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      CAPTURE(r);
      CAPTURE(c);
      CHECK(f.at(r, c) == kAsciiCleaned[r][c]);
      // File row r stands at y = origin_y + r * cell, column c at x = origin_x + c * cell.
      CHECK(f.height(5.0 + 2.0 * c, 7.0 + 2.0 * r) == kAsciiCleaned[r][c]);
    }
  }
  CHECK(f.min_height() == 0.0);
  CHECK(f.max_height() == 12.0);
}

TEST_CASE("dem reader: an ASCII grid without cell_size is placed by its georeference") {
  sprout::test::TempDir dir;
  const auto path = dir.write("grid.asc", kAsciiGrid);
  const HeightField f = sprout::read_dem(DemSpec{path.string(), std::nullopt});
  REQUIRE(f.rows() == 4);
  REQUIRE(f.cols() == 3);
  CHECK(f.cell_size() == 10.0);
  // Nodes at pixel centres: the lower-left pixel's centre is half a cell in from the corner.
  CHECK(f.origin_x() == 1005.0);
  CHECK(f.origin_y() == 2005.0);
  CHECK(f.max_x() == 1025.0);
  CHECK(f.max_y() == 2035.0);
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      CAPTURE(r);
      CAPTURE(c);
      // The file lists the northern row first; the grid's row 0 is the southern one.
      CHECK(f.at(r, c) == kAsciiCleaned[3 - r][c]);
    }
  }
  CHECK(f.height(1005, 2035) == 1.0);   // north-west: the file's first value
  CHECK(f.height(1025, 2005) == 12.0);  // south-east: the file's last value
  CHECK(f.height(1015, 2025) == 0.0);   // the no-data cell
}

TEST_CASE("dem reader: a projected GeoTIFF is placed by its georeference") {
  sprout::test::TempDir dir;
  SUBCASE("north-up (negative pixel height): rows are flipped") {
    const auto path = dir.file("utm.tif");
    write_geotiff(path, utm_tiff(-30));
    const HeightField f = sprout::read_dem(DemSpec{path.string(), std::nullopt});
    REQUIRE(f.rows() == 4);
    REQUIRE(f.cols() == 5);
    CHECK(f.cell_size() == 30.0);
    CHECK(f.origin_x() == 500015.0);
    CHECK(f.origin_y() == 4000000.0 - 4 * 30 + 15);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 5; ++c) CHECK(f.at(r, c) == file_value(3 - r, c));
    }
    CHECK(f.height(500015, 3999985) == file_value(0, 0));  // the north-west pixel's centre
  }
  SUBCASE("south-up (positive pixel height): rows stay in file order") {
    const auto path = dir.file("utm_south_up.tif");
    write_geotiff(path, utm_tiff(30));
    const HeightField f = sprout::read_dem(DemSpec{path.string(), std::nullopt});
    CHECK(f.origin_y() == 4000015.0);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 5; ++c) CHECK(f.at(r, c) == file_value(r, c));
    }
  }
  SUBCASE("with cell_size the georeference is ignored") {
    const auto path = dir.file("utm.tif");
    write_geotiff(path, utm_tiff(-30));
    const HeightField f = sprout::read_dem(DemSpec{path.string(), 1.0});
    CHECK(f.cell_size() == 1.0);
    CHECK(f.origin_x() == 0.0);
    CHECK(f.origin_y() == 0.0);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 5; ++c) CHECK(f.at(r, c) == file_value(r, c));
    }
  }
}

TEST_CASE("dem reader: a no-data value written as a rounded FLT_MAX still matches") {
  sprout::test::TempDir dir;
  const auto path = dir.file("flt_max.tif");
  GeoTiff tiff;
  tiff.cols = tiff.rows = 2;
  tiff.values = {std::numeric_limits<float>::max(), 5, 6, 7};
  tiff.no_data = 3.402823e+38;  // what a text header often holds for FLT_MAX
  write_geotiff(path, tiff);
  const HeightField f = sprout::read_dem(DemSpec{path.string(), 1.0});
  CHECK(f.at(0, 0) == 0.0);
  CHECK(f.max_height() == 7.0);
}

TEST_CASE("dem reader: files that cannot be placed without cell_size ask for it") {
  sprout::test::TempDir dir;
  GeoTiff tiff = utm_tiff(-30);
  SUBCASE("a geographic CRS, in degrees") {
    tiff.geotransform = GeoTransform{105, 0.001, 0, -10, 0, -0.001};
    tiff.epsg = 4326;
  }
  SUBCASE("no georeference at all") {
    tiff.geotransform.reset();
    tiff.epsg = 0;
  }
  SUBCASE("a rotated georeference") {
    tiff.geotransform = GeoTransform{500000, 30, 2, 4000000, 1, -30};
  }
  SUBCASE("non-square pixels") {
    tiff.geotransform = GeoTransform{500000, 30, 0, 4000000, 0, -20};
  }
  const auto path = dir.file("unplaceable.tif");
  write_geotiff(path, tiff);
  const Refusal r = refusal(DemSpec{path.string(), std::nullopt});
  CAPTURE(r.message);
  CHECK(r.field == "terrain.cell_size");
  CHECK(r.message.find("unplaceable.tif") != std::string::npos);
  // Given cell_size, the same file reads in file order.
  CHECK(refusal(DemSpec{path.string(), 1.0}).field == "(accepted)");
}

TEST_CASE("dem reader: the geographic-CRS refusal says why") {
  sprout::test::TempDir dir;
  GeoTiff tiff = utm_tiff(-30);
  tiff.geotransform = GeoTransform{105, 0.001, 0, -10, 0, -0.001};
  tiff.epsg = 4326;
  const auto path = dir.file("wgs84.tif");
  write_geotiff(path, tiff);
  const Refusal r = refusal(DemSpec{path.string(), std::nullopt});
  CHECK(r.message.find("geographic") != std::string::npos);
  CHECK(r.message.find("terrain.cell_size") != std::string::npos);
}

TEST_CASE("dem reader: broken inputs are refused as terrain.file problems") {
  sprout::test::TempDir dir;
  SUBCASE("missing") {
    check_refused_as_file_problem(dir.file("nowhere.tif"), "does not exist");
  }
  SUBCASE("empty") {
    check_refused_as_file_problem(dir.write("empty.tif", ""), "empty");
  }
  SUBCASE("not a raster") {
    check_refused_as_file_problem(dir.write("notes.tif", "this is a text file, not a raster\n"),
                                  "not a raster");
  }
  SUBCASE("truncated") {
    const auto whole = dir.file("whole.tif");
    GeoTiff tiff = utm_tiff(-30);
    tiff.cols = tiff.rows = 64;  // 16 KiB of pixels, so that half the file cuts into them
    tiff.values.assign(64 * 64, 42.0f);
    write_geotiff(whole, tiff);
    std::ifstream in(whole, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    REQUIRE(bytes.size() > 16384);
    // Whichever part GDAL misses first (pixels or directory), the message names the file.
    check_refused_as_file_problem(dir.write("half.tif", bytes.substr(0, bytes.size() / 2)), "");
  }
  SUBCASE("smaller than 2 x 2 pixels") {
    GeoTiff tiff;
    tiff.cols = 5;
    tiff.rows = 1;
    tiff.values.assign(5, 1.0f);
    const auto path = dir.file("line.tif");
    write_geotiff(path, tiff);
    check_refused_as_file_problem(path, "at least 2 x 2");
  }
  SUBCASE("absurdly large, refused before reading, naming the limit") {
    // A VRT declares its size without holding any pixels: 20000 x 10000 costs nothing to write.
    const auto path = dir.write("huge.vrt",
                                "<VRTDataset rasterXSize=\"20000\" rasterYSize=\"10000\">\n"
                                "  <VRTRasterBand dataType=\"Float32\" band=\"1\"/>\n"
                                "</VRTDataset>\n");
    check_refused_as_file_problem(path, "100 million");
  }
}

TEST_CASE("dem reader: a bad cell_size is refused before the file is read") {
  const Refusal r = refusal(DemSpec{"/no/such/file.tif", 0.0});
  CHECK(r.field == "terrain.cell_size");
  CHECK(refusal(DemSpec{"/no/such/file.tif", -1.0}).field == "terrain.cell_size");
}

TEST_CASE("dem reader: the shared ChrismasTerrain DEM reads as the paper's 1045 x 879 map") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  // Expected values from the gdal-bin tools, independently of this reader:
  //   gdalinfo -stats -mm ChrismasTerrain.tif  -> Size is 1045, 879;
  //     STATISTICS_MINIMUM=48.924694061279, STATISTICS_MAXIMUM=296.03619384766 (band 1)
  //   gdallocationinfo -valonly ChrismasTerrain.tif COL ROW -> the pixel values below
  // (run with GDAL_PAM_ENABLED=NO, so that -stats leaves no .aux.xml beside the shared file).
  SUBCASE("in file order, one pixel = one metre: column c at x = c, file row r at y = r") {
    const HeightField f = sprout::read_dem(DemSpec{dem.string(), 1.0, 0.0, 0.0});
    CHECK(f.rows() == 879);
    CHECK(f.cols() == 1045);
    CHECK(f.max_x() == 1044.0);
    CHECK(f.max_y() == 878.0);
    CHECK(f.min_height() == doctest::Approx(48.924694061279).epsilon(1e-9));
    CHECK(f.max_height() == doctest::Approx(296.03619384766).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 0 0     -> 117.203048706055
    CHECK(f.height(0, 0) == doctest::Approx(117.203048706055).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 1044 0  -> 255.063140869141
    CHECK(f.height(1044, 0) == doctest::Approx(255.063140869141).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 0 878   -> 82.3695755004883
    CHECK(f.height(0, 878) == doctest::Approx(82.3695755004883).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 1044 878 -> 219.574996948242
    CHECK(f.height(1044, 878) == doctest::Approx(219.574996948242).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 500 400 -> 201.1513671875
    CHECK(f.height(500, 400) == doctest::Approx(201.1513671875).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 123 456 -> 215.03010559082
    CHECK(f.height(123, 456) == doctest::Approx(215.03010559082).epsilon(1e-9));
    CHECK(f.at(456, 123) == doctest::Approx(215.03010559082).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 800 100 -> 263.638702392578
    CHECK(f.height(800, 100) == doctest::Approx(263.638702392578).epsilon(1e-9));
  }
  SUBCASE("by its georeference (GDA94 / MGA zone 48, 5 m pixels, north up)") {
    // gdalinfo: Origin = (566710, 8842640), Pixel Size = (5, -5), Lower Left (566710, 8838245).
    const HeightField f = sprout::read_dem(DemSpec{dem.string(), std::nullopt});
    CHECK(f.cell_size() == 5.0);
    CHECK(f.origin_x() == doctest::Approx(566712.5));
    CHECK(f.origin_y() == doctest::Approx(8838247.5));
    // The south-west pixel is the file's last row: gdallocationinfo ... 0 878 -> 82.3695755004883
    CHECK(f.at(0, 0) == doctest::Approx(82.3695755004883).epsilon(1e-9));
    // gdallocationinfo -valonly ChrismasTerrain.tif 0 0 -> 117.203048706055 (north-west)
    CHECK(f.height(566712.5, 8842637.5) == doctest::Approx(117.203048706055).epsilon(1e-9));
  }
}
