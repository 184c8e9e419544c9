#pragma once
// sprout's modules: libraries of sprout's own that a shared build loads at run time instead of
// linking, so that a process maps what they bring (GDAL, pagmo) only once it uses them. They are
// built and installed beside libsprout_core, and looked for there, not on the library path, so
// that the build tree, an installed prefix and the Python module each find their own.
#include <string>

#include "sprout/base/version.hpp"

namespace sprout {

// The address of `symbol` in the module `file_name` (say "libsprout_gdal.so") beside the
// libsprout_core of this process, loading the module first if needed; it is never unloaded.
// Throws std::runtime_error "<what>, the module '<path>', cannot be loaded: <reason>", the reason
// being dlerror()'s text, a missing symbol, or a module of another sprout version.
void* module_symbol(const std::string& file_name, const char* symbol, const std::string& what);

}  // namespace sprout

// Every module defines its version with SPROUT_MODULE_VERSION(entry), entry being the symbol the
// host looks up: `<entry>_version`, a name of its own, since two modules may share a process.
// module_symbol refuses a module whose version is not the core's, since the two pass C++ types to
// each other.
#define SPROUT_MODULE_VERSION(entry)                                                    \
  extern "C" __attribute__((visibility("default"))) const char* const entry##_version = \
      ::sprout::kVersion
