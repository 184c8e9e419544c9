// SPSO's cost model as a sprout plugin (spso_term.hpp): `sprout plan spso.json --plugin
// ./libsprout_spso_plugin.so`, or a scenario that names it in "plugins" (examples/scenarios/
// spso.json). It adds one cost term, "spso", at weight 1; the scenario sets the four built-in
// terms' weights to 0, so that Z is SPSO's F.
#include <memory>

#include "sprout/extension/plugin.hpp"
#include "spso_term.hpp"

namespace {

void register_spso(sprout::PluginHost& host) {
  host.add_cost_term(std::make_shared<spso::SpsoCost>(), 1.0);
}

}  // namespace

SPROUT_PLUGIN("spso", register_spso)
