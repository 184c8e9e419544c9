// A DEM read through GDAL, placed either in file order (given cell_size) or by its georeference.
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dataset.hpp"
#include "operations.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/scenario/terrain_sources.hpp"

namespace sprout::gdal {
namespace {

constexpr const char* kFileField = "terrain.file";
constexpr const char* kCellSizeField = "terrain.cell_size";
// A larger raster is almost certainly not a path-planning map, and would take gigabytes to read.
constexpr double kMaxPixels = 100e6;
// Band 1 is read; a file of thousands of bands is no DEM, and GDAL is slow to read it.
constexpr double kMaxBands = 1000;

// Keeps GDAL's own messages off stderr while it lives; the reader reports problems itself, with
// GDAL's last message in the text. GDAL's handler stack is per thread, so this is thread-safe.
class QuietGdalErrors {
 public:
  QuietGdalErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

// The heights of band 1 in file order: row 0 is the first row stored in the file.
struct Raster {
  std::size_t rows = 0, cols = 0;
  std::vector<float> heights;
};

std::string quoted(const std::string& file) {
  return "'" + file + "'";
}

std::string text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// ": <GDAL's last message>", or nothing when GDAL gave none.
std::string gdal_reason() {
  const std::string message = CPLGetLastErrorMsg();
  return message.empty() ? std::string() : ": " + message;
}

[[noreturn]] void fail(const char* field, const std::string& problem) {
  throw InputError(field, problem);
}

// Checked before GDAL sees the file, because GDAL reports both cases only as "not recognized".
// VSIStatL rather than std::filesystem, so GDAL's virtual paths (/vsizip/ ...) still work.
void require_nonempty_file(const std::string& file) {
  VSIStatBufL status;
  if (VSIStatL(file.c_str(), &status) != 0) fail(kFileField, quoted(file) + " does not exist");
  if (VSI_ISREG(status.st_mode) && status.st_size == 0) {
    fail(kFileField, quoted(file) + " is empty");
  }
}

Dataset open_raster(const std::string& file) {
  // VERBOSE_ERROR makes GDAL say why it could not open the file, for gdal_reason().
  Dataset dataset = open_dataset(file, GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR);
  if (!dataset) fail(kFileField, quoted(file) + " is not a raster GDAL can read" + gdal_reason());
  if (dataset->GetRasterCount() < 1) fail(kFileField, quoted(file) + " has no raster band");
  return dataset;
}

void require_usable_size(const std::string& file, int cols, int rows) {
  const std::string size = std::to_string(cols) + " x " + std::to_string(rows) + " pixels";
  if (cols < 2 || rows < 2) {
    fail(kFileField, quoted(file) + " is " + size + "; a terrain needs at least 2 x 2");
  }
  if (static_cast<double>(cols) * static_cast<double>(rows) > kMaxPixels) {
    fail(kFileField, quoted(file) + " is " + size + ", more than the limit of 100 million pixels");
  }
}

// What GDAL allocates to read band 1 follows the file's layout, not just its size: a block holds
// every band of a pixel-interleaved file, and a corrupt header can declare blocks far larger than
// the raster. Both are refused before GDAL allocates gigabytes (found by fuzzing the reader).
void require_usable_layout(GDALDataset& dataset, const std::string& file, int cols, int rows) {
  const double bands = dataset.GetRasterCount();
  const double pixels = static_cast<double>(cols) * static_cast<double>(rows);
  if (bands > kMaxBands) {
    fail(kFileField, quoted(file) + " has " + text(bands) +
                         " bands, more than the limit of 1000 bands (a DEM has one)");
  }
  if (pixels * bands > kMaxPixels) {
    fail(kFileField, quoted(file) + " holds " + text(bands) + " bands of " + std::to_string(cols) +
                         " x " + std::to_string(rows) +
                         " pixels, more than the limit of 100 million values");
  }
  int block_cols = 0, block_rows = 0;
  dataset.GetRasterBand(1)->GetBlockSize(&block_cols, &block_rows);
  const double block = static_cast<double>(block_cols) * static_cast<double>(block_rows);
  // A tile may overhang a small raster (256 x 256 tiles on a 3 x 3 map), never by this much.
  constexpr double kTileSlack = 4096.0 * 4096.0;
  if (block > std::max(pixels, kTileSlack)) {
    fail(kFileField, quoted(file) + " declares blocks of " + std::to_string(block_cols) + " x " +
                         std::to_string(block_rows) + " pixels, larger than the raster (corrupt?)");
  }
}

// The band's no-data value as the float the cells hold. A float band's no-data is often written
// as text that misses FLT_MAX by a rounding (-3.402823e+38); such a value means FLT_MAX itself.
float no_data_marker(double no_data) {
  constexpr double kFloatMax = std::numeric_limits<float>::max();
  // Beyond float range, too, no cell can hold anything but +-FLT_MAX (or +-inf, cleaned anyway).
  if (std::fabs(no_data) >= kFloatMax * (1 - 1e-6)) {
    return static_cast<float>(std::copysign(kFloatMax, no_data));
  }
  return static_cast<float>(no_data);
}

// No-data cells read as ground level (cost-model §5). NaN no-data needs nothing here: HeightField
// turns NaN cells into 0 itself.
void zero_no_data(GDALRasterBand& band, std::vector<float>& heights) {
  int has_no_data = 0;
  const double no_data = band.GetNoDataValue(&has_no_data);
  if (!has_no_data || std::isnan(no_data)) return;
  std::replace(heights.begin(), heights.end(), no_data_marker(no_data), 0.0f);
}

Raster read_band_1(GDALDataset& dataset, const std::string& file) {
  const int cols = dataset.GetRasterXSize(), rows = dataset.GetRasterYSize();
  require_usable_size(file, cols, rows);
  require_usable_layout(dataset, file, cols, rows);
  Raster raster;
  raster.rows = static_cast<std::size_t>(rows);
  raster.cols = static_cast<std::size_t>(cols);
  raster.heights.resize(raster.rows * raster.cols);
  GDALRasterBand& band = *dataset.GetRasterBand(1);
  CPLErrorReset();
  const CPLErr status = band.RasterIO(GF_Read, 0, 0, cols, rows, raster.heights.data(), cols, rows,
                                      GDT_Float32, 0, 0, nullptr);
  // Some drivers report a short read only through the error state, so check both.
  if (status != CE_None || CPLGetLastErrorType() == CE_Failure) {
    fail(kFileField, quoted(file) + " could not be read (truncated or corrupt?)" + gdal_reason());
  }
  zero_no_data(band, raster.heights);
  return raster;
}

// Checked before the file is read, so that a typo does not cost the reading of a large file.
void validate_file_order_placement(const DemSpec& spec) {
  if (!spec.cell_size) return;
  const double cell = *spec.cell_size;
  if (!std::isfinite(cell) || cell <= 0) {
    fail(kCellSizeField, "must be a positive number of metres, got " + text(cell));
  }
  if (!std::isfinite(spec.origin_x) || !std::isfinite(spec.origin_y)) {
    fail("terrain.origin", "must be finite");
  }
}

HeightField place_in_file_order(Raster raster, const DemSpec& spec) {
  return HeightField(raster.rows, raster.cols, *spec.cell_size, spec.origin_x, spec.origin_y,
                     std::move(raster.heights));
}

[[noreturn]] void fail_georeference(const std::string& file, const std::string& problem) {
  fail(kCellSizeField,
       quoted(file) + " " + problem +
           "; give terrain.cell_size (and terrain.origin) to place it in file order");
}

// The geotransform maps pixel (col, row) to (gt0 + col*gt1 + row*gt2, gt3 + col*gt4 + row*gt5).
// Only an unrotated, square-pixelled, west-to-east one maps onto a HeightField.
void require_plain_geotransform(const double (&gt)[6], const std::string& file) {
  if (!std::all_of(gt, gt + 6, [](double v) { return std::isfinite(v); })) {
    fail_georeference(file, "has a georeference that is not finite");
  }
  if (gt[2] != 0 || gt[4] != 0) fail_georeference(file, "has a rotated georeference");
  if (!(gt[1] > 0)) fail_georeference(file, "has pixels that run east to west");
  const double width = std::fabs(gt[1]), height = std::fabs(gt[5]);
  if (std::fabs(width - height) > 1e-9 * std::max(width, height)) {
    fail_georeference(file, "has non-square pixels (" + text(width) + " x " + text(height) + ")");
  }
}

// Reverses the row order in place, so that the grid's row 0 is the file's last row.
void flip_rows(Raster& raster) {
  auto row = [&](std::size_t r) {
    return raster.heights.begin() + static_cast<std::ptrdiff_t>(r * raster.cols);
  };
  for (std::size_t top = 0, bottom = raster.rows - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(row(top), row(top + 1), row(bottom));
  }
}

HeightField place_by_georeference(GDALDataset& dataset, Raster raster, const std::string& file) {
  double gt[6];
  if (dataset.GetGeoTransform(gt) != CE_None) fail_georeference(file, "has no georeference");
  require_plain_geotransform(gt, file);
  const OGRSpatialReference* crs = dataset.GetSpatialRef();
  // No CRS at all (an ASCII grid without its .prj) is taken to be in metres; degrees never are.
  if (crs != nullptr && crs->IsGeographic()) {
    fail_georeference(file, "is in a geographic CRS (degrees, not metres)");
  }
  // Nodes stand at pixel centres. North-up files (gt5 < 0) store the northern row first; the
  // grid wants the southern row first.
  const double origin_x = gt[0] + 0.5 * gt[1];
  double origin_y = gt[3] + 0.5 * gt[5];
  if (gt[5] < 0) {
    origin_y = gt[3] + (static_cast<double>(raster.rows) - 0.5) * gt[5];
    flip_rows(raster);
  }
  // Finite parts can still overflow (a pixel of 1e308 m).
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    fail_georeference(file, "has a georeference beyond the range of numbers");
  }
  return HeightField(raster.rows, raster.cols, gt[1], origin_x, origin_y,
                     std::move(raster.heights));
}

}  // namespace

HeightField read_dem(const DemSpec& spec) {
  validate_file_order_placement(spec);
  require_nonempty_file(spec.file);
  QuietGdalErrors quiet;
  Dataset dataset = open_raster(spec.file);
  Raster raster = read_band_1(*dataset, spec.file);
  if (spec.cell_size) return place_in_file_order(std::move(raster), spec);
  return place_by_georeference(*dataset, std::move(raster), spec.file);
}

}  // namespace sprout::gdal
