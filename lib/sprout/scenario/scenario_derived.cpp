// What a scenario derives from its fields when it is built: the threats' zones (radii, cost-model
// §2) with their spatial index, and the terrain, generated (synthetic) or read (DEM).
#include <memory>

#include "sprout/scenario/scenario.hpp"
#include "sprout/scenario/terrain_sources.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout {

void build_derived(Scenario& s) {
  s.zones.clear();
  for (const auto& t : s.threats) s.zones.push_back(make_zone(t, s.uav.speed, s.uav.safe_radius));
  s.threat_index = std::make_shared<const ThreatIndex>(s.zones);
  s.terrain.reset();
  if (s.terrain_spec.kind == TerrainKind::synthetic) {
    SyntheticTerrainSpec spec = s.terrain_spec.synthetic;
    spec.x_min = s.bounds.min.x();
    spec.x_max = s.bounds.max.x();
    spec.y_min = s.bounds.min.y();
    spec.y_max = s.bounds.max.y();
    s.terrain = std::make_shared<HeightField>(make_synthetic_terrain(spec));
  } else if (s.terrain_spec.kind == TerrainKind::dem) {
    s.terrain = std::make_shared<HeightField>(read_dem(s.terrain_spec.dem));
  }
}

}  // namespace sprout
