#pragma once
// The altitude profile of a path: its altitude z against the horizontal distance flown, the
// terrain beneath it, the altitude band [h_min, h_max], and the threat zones its vertical section
// cuts (a sphere's as chords, a cylinder's as a rectangle from its bottom to its top, hatched).
#include <vector>

#include "sprout/figures/svg_style.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::svg {

// Draws the profile of each path into `plot`, with axes, in a group of class "profile". The
// x axis spans the longest path. The terrain (filled) and the threat sections are those beneath
// the first path; each other path (such as the seed) flies over other ground, drawn as a thin
// dotted line in its colour to its end.
void draw_profile(Writer& w, const Box& plot, const Scenario& scenario,
                  const std::vector<StyledPath>& paths);

// The legend lines for the profile's own symbols: the terrain and the altitude band.
std::vector<LegendEntry> profile_symbols(const Scenario& scenario);

}  // namespace sprout::svg
