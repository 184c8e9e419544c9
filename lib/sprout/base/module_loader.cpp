#include "sprout/base/module_loader.hpp"

#include <dlfcn.h>

#include <bit>
#include <filesystem>
#include <stdexcept>

#include "sprout/base/version.hpp"

namespace sprout {
namespace {

// The folder of the libsprout_core this code was loaded from.
std::filesystem::path core_folder() {
  Dl_info info{};
  if (dladdr(std::bit_cast<const void*>(&core_folder), &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  return std::filesystem::path(info.dli_fname).parent_path();
}

}  // namespace

void* module_symbol(const std::string& file_name, const char* symbol, const std::string& what) {
  const std::filesystem::path folder = core_folder();
  const std::string file = (folder / file_name).string();
  const auto fail = [&](const std::string& why) {
    throw std::runtime_error(what + ", the module '" + file + "', cannot be loaded: " + why +
                             " (it must be installed beside libsprout_core)");
  };
  if (folder.empty()) fail("the folder of libsprout_core is unknown");
  dlerror();
  // Never closed: what the module made (seeders, frames) and its libraries' own state live as
  // long as the process. Loading it again only counts a reference.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    fail(error ? error : "unknown error");
  }
  const auto* version =
      static_cast<const char* const*>(dlsym(handle, (std::string(symbol) + "_version").c_str()));
  const std::string built_for = version && *version ? *version : "(unknown)";
  if (built_for != kVersion) {
    fail("it belongs to sprout " + built_for + ", this is sprout " + kVersion);
  }
  void* address = dlsym(handle, symbol);
  if (!address) fail("it has no " + std::string(symbol));
  return address;
}

}  // namespace sprout
