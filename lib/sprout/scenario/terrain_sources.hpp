#pragma once
// Where a height field comes from: generated (deterministic, from a seed) or read from a DEM file.
#include <cstdint>
#include <optional>
#include <string>

#include "sprout/scenario/height_field.hpp"

namespace sprout {

// Smooth rolling hills over the box [x_min,x_max]x[y_min,y_max], deterministic in `seed` on every
// platform (no std:: distributions, whose output differs between standard libraries).
struct SyntheticTerrainSpec {
  double x_min = 0, x_max = 1045, y_min = 0, y_max = 879;
  double cell_size = 5.0;     // grid spacing, m
  int hills = 14;             // number of Gaussian hills
  double max_height = 250.0;  // the highest grid node is scaled to exactly this, m
  std::uint64_t seed = 1;
};
HeightField make_synthetic_terrain(const SyntheticTerrainSpec& spec);

// A DEM read through GDAL (GeoTIFF, ESRI ASCII grid, SRTM .hgt, anything GDAL reads), band 1.
// With cell_size: node (r, c) of the file (row 0 = first row in the file) is placed at
// (origin_x + c*cell_size, origin_y + r*cell_size), as the paper and SPSO read their DEM.
// Without: the file's georeference places it, x east, y north (rows flipped so row 0 is south);
// a file with no georeference, a rotated one, non-square pixels or a geographic (degree) CRS is an
// error asking for cell_size.
struct DemSpec {
  std::string file;
  std::optional<double> cell_size;
  double origin_x = 0, origin_y = 0;
};
// Throws InputError with field "terrain.file" (or "terrain.cell_size") naming the problem: missing,
// empty, truncated or non-raster file, unreadable band, no usable georeference.
HeightField read_dem(const DemSpec& spec);

}  // namespace sprout
