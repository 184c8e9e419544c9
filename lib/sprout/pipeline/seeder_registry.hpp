#pragma once
// Seeders by name, filled by one explicit function (sprout/plugins/builtin_seeders.hpp for sprout's
// own; a user registers theirs the same way).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sprout/pipeline/named_options.hpp"
#include "sprout/pipeline/named_registry.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout {

struct SeederInfo {
  std::string name;
  std::string description;                // one line
  std::vector<std::string> capabilities;  // e.g. "multi_candidate", "uses_terrain"
  std::vector<OptionSpec> options;        // named options with defaults and ranges
  std::function<std::unique_ptr<Seeder>(const OptionValues&)> create;
};

struct SeederRegistryTraits {
  static constexpr const char* option = "seeder";
  static constexpr const char* kind = "seeder";
  static constexpr const char* also_valid = "";
};
using SeederRegistry = NamedRegistry<SeederInfo, SeederRegistryTraits>;

}  // namespace sprout
