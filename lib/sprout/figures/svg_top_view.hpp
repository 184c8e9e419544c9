#pragma once
// The top view of a scenario (paper Fig. 11): the terrain relief, each threat's hard radius
// (filled for a sphere, hatched for a cylinder) and danger radius (outlined), start and target,
// and paths, in the x-y plane at one scale for x and y. Where a path crosses a disk under or over
// the zone, it is drawn lighter there (and, if asked, labelled with how it clears).
#include <vector>

#include "sprout/figures/svg_relief.hpp"
#include "sprout/figures/svg_style.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::svg {

// The largest plot box inside `available` whose x and y scales are equal, at its top-left corner.
Box top_view_box(const Scenario& scenario, const Box& available);

// Draws the map into `plot` (from top_view_box) with axes in metres. Returns the heights the
// relief spans (empty when the scenario has no terrain).
HeightRange draw_top_view(Writer& w, const Box& plot, const Scenario& scenario,
                          const std::vector<StyledPath>& paths);

// The legend lines for the map's symbols other than the paths: start, target, the radii.
std::vector<LegendEntry> top_view_symbols(const Scenario& scenario);

}  // namespace sprout::svg
