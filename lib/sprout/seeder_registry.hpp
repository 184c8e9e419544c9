#pragma once
// Seeders by name. Filled by one explicit function (plugins/builtin_seeders.hpp for sprout's own;
// a user registers theirs the same way): self-registering statics would vanish when linked from a
// static library.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sprout/named_options.hpp"
#include "sprout/seeder.hpp"

namespace sprout {

struct SeederInfo {
  std::string name;
  std::string description;                // one line
  std::vector<std::string> capabilities;  // e.g. "multi_candidate", "uses_terrain"
  std::vector<OptionSpec> options;        // named options with defaults and ranges
  std::function<std::unique_ptr<Seeder>(const OptionValues&)> create;
};

class SeederRegistry {
 public:
  // Throws std::invalid_argument on a duplicate or empty name.
  void add(SeederInfo info);
  // Throws InputError("--seeder", ...) naming the known seeders when there is none of that name.
  const SeederInfo& info(const std::string& name) const;
  OptionValues default_options(const std::string& name) const;
  std::unique_ptr<Seeder> create(const std::string& name, const OptionValues& options) const;
  std::vector<std::string> names() const;

 private:
  std::vector<SeederInfo> seeders_;
};

}  // namespace sprout
