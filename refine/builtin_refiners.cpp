#include "builtin_refiners.hpp"

namespace sprout {

void register_builtin_refiners(RefinerRegistry& /*registry*/) {}

RefinerRegistry builtin_refiner_registry() {
  RefinerRegistry registry;
  register_builtin_refiners(registry);
  return registry;
}

}  // namespace sprout
