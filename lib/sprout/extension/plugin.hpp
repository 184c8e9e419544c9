#pragma once
// Writing a plugin: a shared library that adds cost terms and seeders to sprout at run time
// (`sprout plan --plugin ./libmy_plugin.so`, plugin_set.hpp loads it). The library exports one C
// function, sprout_plugin_entry, which SPROUT_PLUGIN defines:
//
//   void register_mine(sprout::PluginHost& host) {
//     host.add_cost_term(std::make_shared<MyTerm>(), 1.0);
//     host.add_seeder(my_seeder_info());
//   }
//   SPROUT_PLUGIN("my_plugin", register_mine)
//
// Versioning: the entry carries the sprout version the plugin was compiled against, and sprout
// loads a plugin only when that equals its own kVersion. C++ types (CostTerm, SeederInfo,
// Scenario) cross the boundary, and sprout promises no binary compatibility between versions;
// refusing is better than a crash. Build a plugin with the same compiler and standard library as
// sprout, against the installed package (find_package(sprout), link sprout::core).
#include <cstdint>
#include <memory>

#include "sprout/base/version.hpp"
#include "sprout/objective/cost_term.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout {

// What a plugin's registration function is given. Names must be new: a term or seeder whose
// name sprout or an earlier plugin already uses is refused.
class PluginHost {
 public:
  virtual ~PluginHost() = default;
  // A cost term, added to every objective the command builds, with this weight; `--weight
  // name=value` changes it like a built-in term's. Throws InputError for a bad weight.
  virtual void add_cost_term(std::shared_ptr<const CostTerm> term, double weight) = 0;
  // A seeder, then usable as `--seeder NAME` and listed by `sprout list`.
  virtual void add_seeder(SeederInfo info) = 0;
};

// The layout of SproutPluginEntry. Its first two fields keep their types and places in every
// version, so that any sprout can read what a plugin was built for before it touches the rest.
inline constexpr std::uint32_t kPluginEntryLayout = 1;

}  // namespace sprout

// What sprout_plugin_entry returns: plain data of standard layout, so that the host can read the
// first two fields of an entry from any version.
struct SproutPluginEntry {
  std::uint32_t layout;        // kPluginEntryLayout of the sprout the plugin was built with
  const char* sprout_version;  // kVersion of the sprout the plugin was built with
  const char* name;            // the plugin's name, for `sprout list`
  void (*register_plugin)(sprout::PluginHost& host);  // may throw; the plugin is then refused
};

// The one symbol sprout looks up in a plugin: extern "C" const SproutPluginEntry*
// sprout_plugin_entry(), with C linkage so that its name is not mangled.
using SproutPluginEntryFunction = const SproutPluginEntry* (*)();

#define SPROUT_PLUGIN_ENTRY_SYMBOL "sprout_plugin_entry"

// Defines the plugin's entry point; the version fields are those of the headers it is compiled
// with, which is the point. Use once per plugin, at namespace scope.
#define SPROUT_PLUGIN(plugin_name, register_function)                                      \
  extern "C" __attribute__((visibility("default"))) const SproutPluginEntry*               \
  sprout_plugin_entry() {                                                                  \
    static const SproutPluginEntry entry{::sprout::kPluginEntryLayout, ::sprout::kVersion, \
                                         plugin_name, register_function};                  \
    return &entry;                                                                         \
  }
