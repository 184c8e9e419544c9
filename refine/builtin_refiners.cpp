#include "sprout/refine/builtin_refiners.hpp"

#include "ipopt/ipopt_refiner.hpp"
#include "nlopt/nlopt_refiner.hpp"

namespace sprout {

void register_builtin_refiners(RefinerRegistry& registry) {
  registry.add(ipopt::ipopt_info());
  register_nlopt_refiners(registry);
}

RefinerRegistry builtin_refiner_registry() {
  RefinerRegistry registry;
  register_builtin_refiners(registry);
  return registry;
}

}  // namespace sprout
