#pragma once
// Everything sprout does with GDAL (reading a DEM, its CRS, converting a DEM's coordinates to
// WGS 84) lives in the GDAL module (lib/gdal/). In a shared build it is a library of its own,
// libsprout_gdal.so beside libsprout_core, loaded on first use: a process that never reads a DEM
// never maps GDAL and the hundred libraries it brings, which cost 75 ms of every start-up. In a
// static build it is linked into the core, and nothing is loaded.
#include <memory>
#include <string>

#include "sprout/scenario/geo_reference.hpp"
#include "sprout/scenario/height_field.hpp"
#include "sprout/scenario/terrain_sources.hpp"

namespace sprout {

// The coordinate system a DEM file declares.
struct DemCrs {
  bool present = false;    // the file opened and declares a CRS
  bool projected = false;  // in metres, not degrees
  std::string wkt;         // the CRS as WKT, when present
};

// What the module does, reached as function pointers so that the core never names a symbol of
// the module (which a shared core could not link).
struct GdalOperations {
  // read_dem of terrain_sources.hpp; throws InputError.
  HeightField (*read_dem)(const DemSpec& spec);
  // The DEM's CRS; present is false when the file cannot be opened or declares none.
  DemCrs (*read_dem_crs)(const std::string& file);
  // Through the CRS (WKT) to WGS 84; throws InputError("geo", ...) when it cannot be converted.
  std::unique_ptr<GeoFrame> (*make_projected_frame)(const std::string& wkt);
};

// The module's operations, loaded on the first call (thread-safe; the module stays loaded).
// Throws std::runtime_error naming the module's file and the loader's reason when it is missing
// or unusable (module_loader.hpp): an installation problem, not bad input.
const GdalOperations& gdal_operations();

}  // namespace sprout

// The module's one entry point, looked up by this name.
#define SPROUT_GDAL_ENTRY_SYMBOL "sprout_gdal_operations"
extern "C" const sprout::GdalOperations* sprout_gdal_operations();
