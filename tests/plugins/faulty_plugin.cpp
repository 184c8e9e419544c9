// Plugins sprout must refuse, one per fault, built from this file by tests/CMakeLists.txt with
// SPROUT_TEST_FAULT set to: wrong_version (the entry names another sprout version), no_entry
// (a shared library without sprout_plugin_entry), duplicate_term (registers a term named
// "length", which sprout has).
#include <memory>

#include "sprout/extension/plugin.hpp"
#include "sprout/objective/standard_terms.hpp"

namespace {

[[maybe_unused]] void register_duplicate(sprout::PluginHost& host) {
  host.add_cost_term(std::make_shared<sprout::LengthTerm>(), 1.0);
}

[[maybe_unused]] void register_nothing(sprout::PluginHost&) {}

}  // namespace

#if defined(SPROUT_TEST_FAULT_wrong_version)
// What SPROUT_PLUGIN writes, but with the version of an older sprout.
extern "C" __attribute__((visibility("default"))) const SproutPluginEntry* sprout_plugin_entry() {
  static const SproutPluginEntry entry{sprout::kPluginEntryLayout, "0.0.1", "wrong_version",
                                       register_nothing};
  return &entry;
}
#elif defined(SPROUT_TEST_FAULT_duplicate_term)
SPROUT_PLUGIN("duplicate_term", register_duplicate)
#elif defined(SPROUT_TEST_FAULT_no_entry)
extern "C" __attribute__((visibility("default"))) int not_a_sprout_plugin() {
  return 1;
}
#else
#error "define SPROUT_TEST_FAULT_<fault>"
#endif
