#pragma once
// The GDAL module's operations (sprout/scenario/gdal_module.hpp says what each does). Named apart
// from the core's own read_dem: a call inside the module must not bind to the core's forwarder,
// which would call the module again.
#include <memory>
#include <string>

#include "sprout/scenario/gdal_module.hpp"

namespace sprout::gdal {

HeightField read_dem(const DemSpec& spec);
DemCrs read_dem_crs(const std::string& file);
std::unique_ptr<GeoFrame> make_projected_frame(const std::string& wkt);

}  // namespace sprout::gdal
