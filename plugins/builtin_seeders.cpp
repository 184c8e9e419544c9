#include "sprout/plugins/builtin_seeders.hpp"

#include "gwo/gwo_seeder.hpp"
#include "plant_growth/plant_growth_seeder.hpp"
#include "pso/pso_seeder.hpp"
#include "rrt/rrt_seeder.hpp"

namespace sprout {

void register_builtin_seeders(SeederRegistry& registry) {
  registry.add(plant_growth::mspgpp_info());
  registry.add(plant_growth::pgpp_info());
  // The paper's order of comparison (§IV-B): the rivals after the plant-growth planners.
  registry.add(pso::pso_info());
  registry.add(gwo::gwo_info());
  registry.add(rrt::rrt_info());
}

SeederRegistry builtin_seeder_registry() {
  SeederRegistry registry;
  register_builtin_seeders(registry);
  return registry;
}

}  // namespace sprout
