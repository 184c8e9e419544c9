#pragma once
// Figures as SVG text, written by sprout itself (no plotting library at run time): a convergence
// plot (paper Fig. 9-10) and a top view of paths over the terrain with threat circles (Fig. 11).
#include <string>
#include <vector>

#include "sprout/scenario/scenario.hpp"

namespace sprout {

struct Series {
  std::string label;
  std::vector<double> values;  // one per iteration; non-finite values leave a gap
};

// Best Z against iteration, one line per series, with axes, ticks and a legend.
std::string convergence_svg(const std::string& title, const std::vector<Series>& series);

struct LabelledPath {
  std::string label;
  Waypoints path;
  bool dashed = false;
};

// The x-y plane of the scenario's box: the terrain as shaded relief (when there is one),
// each threat's hard radius (filled) and danger radius (outlined) at its centre, start and target,
// and the paths, with a legend.
std::string top_view_svg(const std::string& title, const Scenario& scenario,
                         const std::vector<LabelledPath>& paths);

// The colour of the i-th series or path (a fixed, colour-blind-friendly cycle).
const char* series_colour(std::size_t i);

}  // namespace sprout
