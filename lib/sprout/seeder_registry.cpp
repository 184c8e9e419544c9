#include "sprout/seeder_registry.hpp"

#include <stdexcept>

#include "sprout/input_error.hpp"
#include "sprout/json_fields.hpp"

namespace sprout {

void SeederRegistry::add(SeederInfo info) {
  if (info.name.empty() || !info.create) {
    throw std::invalid_argument("SeederRegistry::add: a seeder needs a name and a factory");
  }
  for (const auto& s : seeders_) {
    if (s.name == info.name) {
      throw std::invalid_argument("SeederRegistry::add: '" + info.name + "' is registered twice");
    }
  }
  seeders_.push_back(std::move(info));
}

const SeederInfo& SeederRegistry::info(const std::string& name) const {
  for (const auto& s : seeders_) {
    if (s.name == name) return s;
  }
  const auto all = names();
  const std::string hint = closest_name(name, all);
  std::string known;
  for (const auto& n : all) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--seeder", "no seeder named '" + name + "'" +
                                   (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                   "; seeders: " + known);
}

OptionValues SeederRegistry::default_options(const std::string& name) const {
  return OptionValues(info(name).options);
}

std::unique_ptr<Seeder> SeederRegistry::create(const std::string& name,
                                               const OptionValues& options) const {
  return info(name).create(options);
}

std::vector<std::string> SeederRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& s : seeders_) n.push_back(s.name);
  return n;
}

}  // namespace sprout
