#include "sprout/extension/plugin_set.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "sprout/base/input_error.hpp"
#include "sprout/extension/plugin.hpp"
#include "sprout/objective/standard_terms.hpp"

namespace sprout {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// What one plugin's registration hands over; committed to the set only when it all succeeded.
class Collector final : public PluginHost {
 public:
  Collector(std::vector<std::string> taken_terms, std::vector<std::string> taken_seeders)
      : taken_terms_(std::move(taken_terms)), taken_seeders_(std::move(taken_seeders)) {}

  void add_cost_term(std::shared_ptr<const CostTerm> term, double weight) override {
    if (!term) throw std::invalid_argument("add_cost_term was given no term");
    const std::string name = term->name();
    if (name.empty()) throw std::invalid_argument("a cost term needs a name");
    if (!std::isfinite(weight) || weight < 0) {
      throw InputError("weights." + name, "must be a finite number >= 0");
    }
    if (contains(taken_terms_, name)) {
      throw std::invalid_argument("a cost term named '" + name + "' exists already");
    }
    taken_terms_.push_back(name);
    terms.push_back({std::move(term), weight, {}});
  }

  void add_seeder(SeederInfo info) override {
    if (info.name.empty() || !info.create) {
      throw std::invalid_argument("a seeder needs a name and a factory");
    }
    if (contains(taken_seeders_, info.name)) {
      throw std::invalid_argument("a seeder named '" + info.name + "' exists already");
    }
    taken_seeders_.push_back(info.name);
    seeders.push_back({std::move(info), {}});
  }

  std::vector<PluginTerm> terms;
  std::vector<PluginSeeder> seeders;

 private:
  std::vector<std::string> taken_terms_, taken_seeders_;
};

std::vector<std::string> standard_term_names() {
  return {LengthTerm().name(), AltitudeTerm().name(), ThreatTerm().name(), ManeuverTerm().name()};
}

}  // namespace

void PluginSet::load(const std::filesystem::path& file) {
  const std::string shown = file.string();
  const auto fail = [&](const std::string& why) {
    throw InputError("plugin", "'" + shown + "' " + why);
  };
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail("does not exist");
  if (std::filesystem::is_directory(file, ec)) fail("is a folder, not a shared library");
  // An absolute name: dlopen would search the library path for a bare "libx.so" instead of
  // opening the file the user named.
  const std::string absolute = std::filesystem::absolute(file, ec).string();
  if (ec || absolute.empty()) fail("cannot be located: " + ec.message());  // dlopen("") is the host
  dlerror();
  void* handle = dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    std::string why = "is not a loadable shared library: " + std::string(error ? error : "?");
    if (why.find("undefined symbol") != std::string::npos) {
      why += " (built against another sprout? rebuild it against sprout " + std::string(kVersion) +
             ")";
    }
    fail(why);
  }
  if (std::find(handles_.begin(), handles_.end(), handle) != handles_.end()) return;

  void* symbol = dlsym(handle, SPROUT_PLUGIN_ENTRY_SYMBOL);
  if (!symbol) {
    fail("is not a sprout plugin: it exports no " SPROUT_PLUGIN_ENTRY_SYMBOL
         " (define one with SPROUT_PLUGIN, sprout/extension/plugin.hpp)");
  }
  const SproutPluginEntry* entry = std::bit_cast<SproutPluginEntryFunction>(symbol)();
  if (!entry) fail("returned no plugin entry");
  // The layout first: only with the same layout may the other fields be read.
  if (entry->layout != kPluginEntryLayout) {
    fail("has plugin entry layout " + std::to_string(entry->layout) + ", this sprout " + kVersion +
         " reads layout " + std::to_string(kPluginEntryLayout) +
         ": rebuild the plugin against sprout " + kVersion);
  }
  const std::string built_for = entry->sprout_version ? entry->sprout_version : "(unknown)";
  if (built_for != kVersion) {
    fail("was built for sprout " + built_for + ", this is sprout " + kVersion +
         ": rebuild the plugin against sprout " + kVersion);
  }
  if (!entry->register_plugin) fail("has no registration function");
  const std::string name = entry->name && *entry->name ? entry->name : file.stem().string();

  std::vector<std::string> taken_terms = standard_term_names(), taken_seeders;
  for (const auto& t : terms_) taken_terms.push_back(t.term->name());
  for (const auto& s : seeders_) taken_seeders.push_back(s.info.name);
  Collector collector(std::move(taken_terms), std::move(taken_seeders));
  try {
    entry->register_plugin(collector);
  } catch (const std::exception& e) {
    fail("failed to register: " + std::string(e.what()));
  } catch (...) {
    fail("failed to register (it threw something that is not a std::exception)");
  }

  LoadedPlugin loaded{shown, name, {}, {}};
  for (auto& t : collector.terms) {
    loaded.terms.push_back(t.term->name());
    t.plugin = name;
    terms_.push_back(std::move(t));
  }
  for (auto& s : collector.seeders) {
    loaded.seeders.push_back(s.info.name);
    s.plugin = name;
    seeders_.push_back(std::move(s));
  }
  plugins_.push_back(std::move(loaded));
  handles_.push_back(handle);
}

void PluginSet::add_terms_to(Objective& objective) const {
  for (const auto& t : terms_) {
    try {
      objective.add_term(t.term, t.weight);
    } catch (const InputError& e) {
      throw InputError("plugin", "cost term '" + t.term->name() + "' of plugin '" + t.plugin +
                                     "': " + e.problem());
    }
  }
  require_known_weights(objective);
}

void PluginSet::load_for(const Scenario& scenario) {
  for (const auto& file : scenario.plugins) load(file);
}

void PluginSet::add_seeders_to(SeederRegistry& registry) const {
  for (const auto& s : seeders_) {
    try {
      registry.add(s.info);
    } catch (const std::invalid_argument&) {
      throw InputError("plugin", "seeder '" + s.info.name + "' of plugin '" + s.plugin +
                                     "': a seeder of that name is registered already");
    }
  }
}

}  // namespace sprout
