#pragma once
// The figure of one planning run (`sprout plan --svg FILE`): a top view of the path over the
// terrain and threats, the path's altitude profile, and the seeder's convergence, in one SVG.
// The figure of an evaluation (`sprout eval --svg FILE`) has no history, so no convergence panel:
// its caption says the path's Z instead, and its details take the panel's place.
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
  // Z of the first-ranked path after each iteration; +inf or NaN until feasible (gap). Empty (an
  // evaluation): the figure has no convergence panel.
  std::vector<double> history;
  // The final path's Z when it is not the last of the history (after refinement): drawn as a
  // dashed line across the convergence panel. NaN: none.
  double final_z = std::numeric_limits<double>::quiet_NaN();
  std::string caption;  // a line under the title, such as the path's Z; empty: none
  // Without a history: lines in the right column where a plan's convergence panel would be, such
  // as why an evaluated path is not feasible and its terms. Long lines wrap.
  std::vector<std::string> details;
  std::string path_label = "path";
  std::string seed_label = "seed (before refinement)";
};

// One SVG document: the top view (relief, threats' hard and danger radii, start, target, path,
// seed, and how the path clears the disks it crosses under or over), the altitude profile against
// horizontal distance flown (terrain beneath the path, the altitude band, the threat zones the
// vertical section cuts), and, when there is a history, the first-ranked Z against iteration.
// Works without terrain, threats, seed or history; every number written is finite.
std::string plan_figure_svg(const Scenario& scenario, const PlanFigureData& data);

}  // namespace sprout
