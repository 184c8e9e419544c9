#pragma once
// A registry of named components (seeders, refiners), filled by one explicit function: self-
// registering statics would vanish when linked from a static library. Traits give the field that
// names a component in error messages, in the library's words ("seeder", "refiner"; each front
// end spells it its own way).
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sprout/base/input_error.hpp"
#include "sprout/io/json_fields.hpp"
#include "sprout/pipeline/named_options.hpp"

namespace sprout {

// Info has: std::string name; std::vector<OptionSpec> options; a callable `create(OptionValues)`.
// Traits has: static constexpr const char* option (the field, e.g. "seeder"), kind ("seeder"), and
// also_valid (names the option accepts besides the registered ones, e.g. "none, ").
template <class Info, class Traits>
class NamedRegistry {
 public:
  // Throws std::invalid_argument on an empty or duplicate name, or a missing factory.
  void add(Info info) {
    if (info.name.empty() || !info.create) {
      throw std::invalid_argument(std::string("registry: a ") + Traits::kind +
                                  " needs a name and a factory");
    }
    for (const auto& existing : entries_) {
      if (existing.name == info.name) {
        throw std::invalid_argument("registry: '" + info.name + "' is registered twice");
      }
    }
    entries_.push_back(std::move(info));
  }

  // Throws InputError(Traits::option, ...) naming the known ones when there is none of that name.
  const Info& info(const std::string& name) const {
    for (const auto& entry : entries_) {
      if (entry.name == name) return entry;
    }
    const auto all = names();
    const std::string hint = closest_name(name, all);
    std::string known = Traits::also_valid;
    for (std::size_t i = 0; i < all.size(); ++i) known += (i ? ", " : "") + all[i];
    throw InputError(Traits::option, std::string("no ") + Traits::kind + " named '" + name + "'" +
                                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                         "; " + Traits::kind + "s: " + known);
  }

  OptionValues default_options(const std::string& name) const {
    return OptionValues(info(name).options);
  }

  auto create(const std::string& name, const OptionValues& options) const {
    return info(name).create(options);
  }

  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& entry : entries_) n.push_back(entry.name);
    return n;
  }

 private:
  std::vector<Info> entries_;
};

}  // namespace sprout
