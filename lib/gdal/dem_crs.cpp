// The CRS a DEM file declares, as WKT, for "geo": "dem" (resolve_geo in geo_io.cpp decides).
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "dataset.hpp"
#include "operations.hpp"

namespace sprout::gdal {

DemCrs read_dem_crs(const std::string& file) {
  const Dataset dataset = open_dataset(file, GDAL_OF_RASTER | GDAL_OF_READONLY);
  const OGRSpatialReference* crs = dataset ? dataset->GetSpatialRef() : nullptr;
  DemCrs result;
  if (!crs) return result;
  result.present = true;
  result.projected = crs->IsProjected();
  char* wkt = nullptr;
  crs->exportToWkt(&wkt);
  result.wkt = wkt ? wkt : "";
  CPLFree(wkt);
  return result;
}

}  // namespace sprout::gdal
