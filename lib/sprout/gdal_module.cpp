#include "sprout/gdal_module.hpp"

#include <stdexcept>
#include <string>

#include "sprout/version.hpp"

#ifndef SPROUT_GDAL_LINKED
#include <dlfcn.h>

#include <bit>
#include <filesystem>
#endif

namespace sprout {
namespace {

#ifdef SPROUT_GDAL_LINKED

// A static build: the module's code is part of this library.
const GdalOperations& load_gdal_module() {
  return *sprout_gdal_operations();
}

#else

[[noreturn]] void fail_to_load(const std::string& file, const std::string& why) {
  throw std::runtime_error("DEM support, the GDAL module '" + file + "', cannot be loaded: " + why +
                           " (it must be installed beside libsprout_core)");
}

// Beside the libsprout_core this code was loaded from, wherever that is (the build tree, an
// installed prefix, a Python module's run path): the module is built and installed there, and
// the library path might find another sprout's.
std::string module_file() {
  Dl_info info{};
  if (dladdr(std::bit_cast<const void*>(&module_file), &info) == 0 || info.dli_fname == nullptr) {
    fail_to_load(SPROUT_GDAL_MODULE_FILE, "the folder of libsprout_core is unknown");
  }
  return (std::filesystem::path(info.dli_fname).parent_path() / SPROUT_GDAL_MODULE_FILE).string();
}

const GdalOperations& load_gdal_module() {
  const std::string file = module_file();
  dlerror();
  // Never closed: GeoFrames it made, and GDAL's own state, live as long as the process.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    fail_to_load(file, error ? error : "unknown error");
  }
  void* entry = dlsym(handle, SPROUT_GDAL_ENTRY_SYMBOL);
  if (!entry) fail_to_load(file, "it has no " SPROUT_GDAL_ENTRY_SYMBOL);
  const GdalOperations* operations = std::bit_cast<const GdalOperations* (*)()>(entry)();
  // Another sprout's module (a mixed installation) would disagree on the types it passes.
  const std::string built_for =
      operations && operations->sprout_version ? operations->sprout_version : "(unknown)";
  if (built_for != kVersion) {
    fail_to_load(file, "it belongs to sprout " + built_for + ", this is sprout " + kVersion);
  }
  return *operations;
}

#endif

}  // namespace

const GdalOperations& gdal_operations() {
  // A failed load throws out of the initialisation, so the next call tries again.
  static const GdalOperations& operations = load_gdal_module();
  return operations;
}

}  // namespace sprout
