#include <stdexcept>

#include "sprout/input_error.hpp"
#include "sprout/json_fields.hpp"
#include "sprout/refiner.hpp"

namespace sprout {

void RefinerRegistry::add(RefinerInfo info) {
  if (info.name.empty() || !info.create) {
    throw std::invalid_argument("RefinerRegistry::add: a refiner needs a name and a factory");
  }
  for (const auto& r : refiners_) {
    if (r.name == info.name) {
      throw std::invalid_argument("RefinerRegistry::add: '" + info.name + "' is registered twice");
    }
  }
  refiners_.push_back(std::move(info));
}

const RefinerInfo& RefinerRegistry::info(const std::string& name) const {
  for (const auto& r : refiners_) {
    if (r.name == name) return r;
  }
  const auto all = names();
  const std::string hint = closest_name(name, all);
  std::string known;
  for (const auto& n : all) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--refine", "no refiner named '" + name + "'" +
                                   (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                   "; refiners: none, " + known);
}

OptionValues RefinerRegistry::default_options(const std::string& name) const {
  return OptionValues(info(name).options);
}

std::unique_ptr<Refiner> RefinerRegistry::create(const std::string& name,
                                                 const OptionValues& options) const {
  return info(name).create(options);
}

std::vector<std::string> RefinerRegistry::names() const {
  std::vector<std::string> n;
  for (const auto& r : refiners_) n.push_back(r.name);
  return n;
}

}  // namespace sprout
