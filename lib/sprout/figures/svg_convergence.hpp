#pragma once
// The convergence panel: best Z against iteration, one line per history (paper Figs. 9-10).
#include <limits>
#include <string>
#include <vector>

#include "sprout/figures/svg_writer.hpp"

namespace sprout::svg {

struct ConvergenceLine {
  const std::vector<double>* values = nullptr;  // one per iteration; non-finite = gap
  std::string colour;
};

// A horizontal line across the panel at a value that is no iteration's, such as the Z of the
// refined path; NaN draws none.
struct ConvergenceMark {
  double value = std::numeric_limits<double>::quiet_NaN();
  std::string colour;
};

// Draws the lines into `plot` with axes: iterations from 1 along x, Z along y on a log scale
// when the values spread over more than a factor 4 (rival planners' costs can differ tenfold,
// and a log axis keeps the close ones apart). With nothing finite to draw it says so.
void draw_convergence(Writer& w, const Box& plot, const std::vector<ConvergenceLine>& lines,
                      const ConvergenceMark& mark = {});

}  // namespace sprout::svg
