#include "ipopt/ipopt_formulation.hpp"

#include <algorithm>

namespace sprout::ipopt {

Formulation formulate(const FlatObjective& objective, const PathConstraints& constraints) {
  const Scenario& s = objective.objective().scenario();
  Formulation f{{}, objective.lower_bounds(), objective.upper_bounds()};
  // Scenario::altitude_of is z itself unless the reference is the terrain and there is terrain.
  const bool band_is_z = s.altitude.reference == AltitudeReference::absolute || !s.terrain;
  for (std::size_t c = 0; c < constraints.size(); ++c) {
    const ConstraintKind kind = constraints.info()[c].kind;
    const bool band = kind == ConstraintKind::altitude_min || kind == ConstraintKind::altitude_max;
    if (!(band && band_is_z)) f.rows.push_back(c);
  }
  if (band_is_z) {
    for (std::size_t i = 2; i < f.lower.size(); i += 3) {  // the z of each control point
      f.lower[i] = std::max(f.lower[i], s.altitude.min);
      f.upper[i] = std::min(f.upper[i], s.altitude.max);
    }
  }
  return f;
}

}  // namespace sprout::ipopt
