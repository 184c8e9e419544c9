// The module's entry point: the table of its operations, found by dlsym in a shared build and
// called directly in a static one (sprout/gdal_module.cpp).
#include "operations.hpp"
#include "sprout/base/module_loader.hpp"
#include "sprout/scenario/gdal_module.hpp"

SPROUT_MODULE_VERSION(sprout_gdal_operations);

extern "C" __attribute__((visibility("default"))) const sprout::GdalOperations*
sprout_gdal_operations() {
  static const sprout::GdalOperations operations{
      &sprout::gdal::read_dem,
      &sprout::gdal::read_dem_crs,
      &sprout::gdal::make_projected_frame,
  };
  return &operations;
}
