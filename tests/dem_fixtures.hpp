#pragma once
// Small DEM files written with GDAL at test time (tests never copy the shared DEM).
#include <doctest/doctest.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <array>
#include <filesystem>
#include <optional>
#include <vector>

namespace sprout::test {

struct GeoTiffSpec {
  int cols = 2, rows = 2;
  float value = 0;                                 // every pixel
  std::optional<std::array<double, 6>> transform;  // GDAL's geotransform; none when absent
  int epsg = 0;                                    // 0: no CRS
};

// Writes a one-band Float32 GeoTIFF.
inline void write_geotiff(const std::filesystem::path& path, const GeoTiffSpec& spec) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  REQUIRE(driver != nullptr);
  GDALDataset* dataset =
      driver->Create(path.c_str(), spec.cols, spec.rows, 1, GDT_Float32, nullptr);
  REQUIRE(dataset != nullptr);
  if (spec.transform) {
    std::array<double, 6> gt = *spec.transform;
    REQUIRE(dataset->SetGeoTransform(gt.data()) == CE_None);
  }
  if (spec.epsg != 0) {
    OGRSpatialReference crs;
    REQUIRE(crs.importFromEPSG(spec.epsg) == OGRERR_NONE);
    REQUIRE(dataset->SetSpatialRef(&crs) == CE_None);
  }
  std::vector<float> values(static_cast<std::size_t>(spec.cols) * spec.rows, spec.value);
  REQUIRE(dataset->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, spec.cols, spec.rows, values.data(),
                                              spec.cols, spec.rows, GDT_Float32, 0, 0,
                                              nullptr) == CE_None);
  GDALClose(dataset);
}

}  // namespace sprout::test
