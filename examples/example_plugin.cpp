// A sprout plugin: a shared library that `sprout plan --plugin ./libsprout_example_plugin.so`
// loads. It adds the climb-energy cost term (weight 10; `--weight climb_energy=w` changes it) and
// the detour seeder (`--seeder detour`). Built as build/examples/libsprout_example_plugin.so.
#include <memory>

#include "climb_energy.hpp"
#include "detour_seeder.hpp"
#include "sprout/extension/plugin.hpp"

namespace {

void register_example(sprout::PluginHost& host) {
  host.add_cost_term(std::make_shared<ClimbEnergy>(), 10.0);
  host.add_seeder(detour_seeder_info());
}

}  // namespace

SPROUT_PLUGIN("example", register_example)
