#include "sprout/scenario/gdal_module.hpp"

#ifndef SPROUT_GDAL_LINKED
#include <bit>

#include "sprout/base/module_loader.hpp"
#endif

namespace sprout {
namespace {

const GdalOperations& load_gdal_module() {
#ifdef SPROUT_GDAL_LINKED
  // A static build: the module's code is part of this library.
  return *sprout_gdal_operations();
#else
  using Entry = const GdalOperations* (*)();
  return *std::bit_cast<Entry>(
      module_symbol(SPROUT_GDAL_MODULE_FILE, SPROUT_GDAL_ENTRY_SYMBOL, "DEM support (GDAL)"))();
#endif
}

}  // namespace

const GdalOperations& gdal_operations() {
  // A failed load throws out of the initialisation, so the next call tries again.
  static const GdalOperations& operations = load_gdal_module();
  return operations;
}

}  // namespace sprout
