#pragma once
// The growth lengths a scenario gives when the options leave them at 0 (docs/algorithms.md,
// "Defaults that scale with the problem"), each from those in force before it:
//
//   step          = 20 m * D / D_paper            (about 50 growths from start to target)
//   bond          = min(step / 2, band / 6, R_hard,min / 2)
//   search_radius = 5 * bond                      (5 cubes from the bud to the edge of its range)
//
// D is the start-target distance, D_paper the paper's 993.7 m, band the thickness of the layer
// where nodes may stand, R_hard,min the smallest threat's collision radius (scenario_scale.hpp).
// On the paper's map they are its 20 m, 10 m and 50 m exactly. An option set explicitly (not 0)
// is kept as it is, and the ones after it derive from it: --set step=200 alone gives bond 100 and
// search_radius 500 on a map whose band and threats do not limit them.
#include "plant_growth/growth.hpp"
#include "sprout/scenario/scenario_scale.hpp"

namespace sprout::plant_growth {

// The paper's lengths for its map (docs/algorithms.md, "Defaults, and why").
inline constexpr double kPaperStep = 20.0;
// A cube is at most this fraction of the step: the paper's 10 m cubes under 20 m growths.
inline constexpr double kCubesPerStep = 2.0;
// The search range spans this many cubes from the bud to its edge (the paper's 50 m over 10 m),
// so that a range holds the same ~500 cubes at every scale and a growth costs the same.
inline constexpr double kCubesPerRadius = 5.0;
// At least this many layers of cubes fit in the altitude band, so that a bud can climb and
// descend: without it, 500 m cubes on a 50 km map put both layers next to a bud outside a 300 m
// band, and no cube is ever lit.
inline constexpr double kBandLayers = 6.0;
// A cube is at most half the smallest threat's collision radius, so that every threat darkens
// cubes of the light field (a cube centre falls inside it), as the paper's 10 m cubes do for its
// threats of R_hard >= 33 m.
inline constexpr double kCubesPerHardRadius = 2.0;

// params with its search_radius, bond and step filled in where they are 0.
GrowthParams with_derived_lengths(GrowthParams params, const ScenarioScale& scale);

}  // namespace sprout::plant_growth
