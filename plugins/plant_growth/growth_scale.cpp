#include "plant_growth/growth_scale.hpp"

#include <algorithm>

namespace sprout::plant_growth {

GrowthParams with_derived_lengths(GrowthParams p, const ScenarioScale& scale) {
  if (p.step == 0) p.step = scaled_from_paper(kPaperStep, scale);
  if (p.bond == 0) {
    p.bond = std::min({p.step / kCubesPerStep, scale.band / kBandLayers,
                       scale.smallest_hard_radius / kCubesPerHardRadius});
  }
  if (p.search_radius == 0) p.search_radius = kCubesPerRadius * p.bond;
  return p;
}

}  // namespace sprout::plant_growth
