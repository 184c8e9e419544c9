#pragma once
// The figure of one planning run (`sprout plan --svg FILE`): a top view of the path over the
// terrain and threats, the path's altitude profile, and the seeder's convergence, in one SVG.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sprout/scenario/scenario.hpp"

namespace sprout {

struct PlanFigureData {
  std::string title;
  Waypoints path;                 // the final path (solid)
  std::optional<Waypoints> seed;  // the seed before refinement (dashed); none when not refined
  std::vector<double> history;    // best Z after each iteration; +inf or NaN until feasible (gap)
  // The final path's Z when it is not the last of the history (after refinement): drawn as a
  // dashed line across the convergence panel. NaN: none.
  double final_z = std::numeric_limits<double>::quiet_NaN();
  std::string path_label = "path";
  std::string seed_label = "seed (before refinement)";
};

// One SVG document: the top view (relief, threats' hard and danger radii, start, target, path,
// seed), the altitude profile against horizontal distance flown (terrain beneath the path, the
// altitude band, the threat zones the vertical section cuts), and best Z against iteration.
// Works without terrain, threats, seed or history; every number written is finite.
std::string plan_figure_svg(const Scenario& scenario, const PlanFigureData& data);

}  // namespace sprout
