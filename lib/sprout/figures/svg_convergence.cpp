#include "sprout/figures/svg_convergence.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/figures/svg_axes.hpp"

namespace sprout::svg {

void draw_convergence(Writer& w, const Box& plot, const std::vector<ConvergenceLine>& lines,
                      const ConvergenceMark& mark) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  std::size_t length = 0;
  auto include = [&](double v) {
    if (!std::isfinite(v)) return;
    low = std::min(low, v);
    high = std::max(high, v);
  };
  for (const auto& line : lines) {
    if (!line.values) continue;
    length = std::max(length, line.values->size());
    for (double v : *line.values) include(v);
  }
  include(mark.value);
  const bool anything = std::isfinite(low);
  const bool logarithmic = anything && low > 0 && high / low > 4;
  Scale sy = Scale::linear(0, 1, plot.bottom(), plot.y);
  if (logarithmic) {
    // 5 % of the decades either side, as the linear axis pads 5 % of its range.
    const double pad = std::pow(high / low, 0.05);
    sy = Scale::logarithmic(low / pad, high * pad, plot.bottom(), plot.y);
  } else {
    pad_range(low, high, 0.05);
    sy = Scale::linear(low, high, plot.bottom(), plot.y);
  }
  const Scale sx =
      Scale::linear(1, std::max<double>(2, static_cast<double>(length)), plot.x, plot.right());
  // "first-ranked", not "best": PGPP ranks by length, and the Z of its shortest path may rise.
  const AxesSpec axes{
      "iteration",
      logarithmic ? "Z of the first-ranked path (log scale)" : "Z of the first-ranked path", 8,
      anything ? 6 : 0, true};

  draw_grid(w, plot, sx, sy, axes);
  w.open_clipped_group(plot);
  if (std::isfinite(mark.value)) {
    w.line(plot.x, sy(mark.value), plot.right(), sy(mark.value),
           "class=\"mark\" stroke=\"" + mark.colour +
               "\" stroke-width=\"1.8\" stroke-dasharray=\"7 4\"");
  }
  for (const auto& line : lines) {
    if (!line.values) continue;
    // Each stretch of finite values is one polyline; a stretch of one value is a dot.
    Points run;
    auto flush = [&] {
      if (run.size() == 1) {
        w.circle(run[0].x(), run[0].y(), 2.5, "fill=\"" + line.colour + "\"");
      } else if (run.size() > 1) {
        w.polyline(run, "class=\"history\" fill=\"none\" stroke=\"" + line.colour +
                            "\" stroke-width=\"2\" stroke-linejoin=\"round\"");
      }
      run.clear();
    };
    for (std::size_t i = 0; i < line.values->size(); ++i) {
      const double v = (*line.values)[i];
      if (!std::isfinite(v)) {
        flush();
        continue;
      }
      run.emplace_back(sx(static_cast<double>(i + 1)), sy(v));
    }
    flush();
  }
  w.close_group();
  if (!anything) {
    w.text(plot.centre_x(), plot.centre_y(),
           length == 0 ? "no history" : "no feasible path in the history",
           "text-anchor=\"middle\" fill=\"#666\"");
  }
  draw_axes(w, plot, sx, sy, axes);
}

}  // namespace sprout::svg
