#pragma once
// The pairwise scatter of a Pareto front as SVG, written by sprout itself like its other figures
// (sprout/figures/svg_figures.hpp): one panel per pair of objectives, every member a grey dot, a
// few members marked in colour (the weighted-sum optimum, the extremes) with a legend.
#include <string>
#include <vector>

namespace sprout::pagmo_adapter {

struct MarkedMember {
  std::size_t index;   // into the points
  std::string label;   // for the legend
  std::string colour;  // an SVG colour
};

// points[k] holds one value per name. Panels for every pair (a, b), a < b, three per row.
std::string pairwise_scatter_svg(const std::string& title, const std::vector<std::string>& names,
                                 const std::vector<std::vector<double>>& points,
                                 const std::vector<MarkedMember>& marked);

}  // namespace sprout::pagmo_adapter
