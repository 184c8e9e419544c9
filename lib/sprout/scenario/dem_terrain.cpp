// read_dem (terrain_sources.hpp) is GDAL's work, so the GDAL module does it (gdal_module.hpp).
#include "sprout/scenario/gdal_module.hpp"
#include "sprout/scenario/terrain_sources.hpp"

namespace sprout {

HeightField read_dem(const DemSpec& spec) {
  return gdal_operations().read_dem(spec);
}

}  // namespace sprout
