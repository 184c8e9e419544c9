// The single-panel figures of `sprout bench`, composed from the panels that the plan figure
// (plan_figure.cpp) uses as well.
#include "sprout/figures/svg_figures.hpp"

#include <algorithm>

#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_clearance.hpp"
#include "sprout/figures/svg_convergence.hpp"
#include "sprout/figures/svg_style.hpp"
#include "sprout/figures/svg_top_view.hpp"

namespace sprout {
namespace {

constexpr double kWidth = 820, kHeight = 560;
constexpr double kLeft = 80, kRight = 200, kTop = 50, kBottom = 60;  // plot margins
const svg::Box kPlot{kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom};

void title(svg::Writer& w, const std::string& text) {
  w.text(kWidth / 2, 28, text, "text-anchor=\"middle\" font-size=\"16\"");
}

}  // namespace

const char* series_colour(std::size_t i) {
  return svg::palette(i);
}

std::string convergence_svg(const std::string& text, const std::vector<Series>& series) {
  svg::Writer w(kWidth, kHeight);
  title(w, text);
  std::vector<svg::ConvergenceLine> lines;
  std::vector<svg::LegendEntry> legend;
  for (std::size_t k = 0; k < series.size(); ++k) {
    lines.push_back({&series[k].values, series_colour(k)});
    legend.push_back({svg::LegendEntry::Symbol::line, series_colour(k), series[k].label});
  }
  svg::draw_convergence(w, kPlot, lines);
  svg::draw_legend(w, kPlot.right() + 20, kTop, legend);
  return w.finish();
}

std::string top_view_svg(const std::string& text, const Scenario& scenario,
                         const std::vector<LabelledPath>& paths) {
  svg::Writer w(kWidth, kHeight);
  title(w, text);
  const svg::Box plot = svg::top_view_box(scenario, kPlot);
  std::vector<svg::StyledPath> styled;
  std::vector<svg::LegendEntry> legend;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    styled.push_back({paths[k].label, &paths[k].path, series_colour(k), paths[k].dashed});
    legend.push_back(
        {svg::LegendEntry::Symbol::line, series_colour(k), paths[k].label, paths[k].dashed});
  }
  const svg::HeightRange heights = svg::draw_top_view(w, plot, scenario, styled);
  const bool lighter = std::any_of(paths.begin(), paths.end(), [&](const LabelledPath& p) {
    return svg::clears_some_disk(scenario.zones, p.path);
  });
  if (lighter) legend.push_back(svg::clear_stretch_legend());
  for (auto& e : svg::top_view_symbols(scenario)) legend.push_back(std::move(e));
  const double x = plot.right() + 20;
  const double below = svg::draw_legend(w, x, kTop, legend);
  if (scenario.terrain) svg::draw_height_bar(w, x, below + 8, 150, heights);
  return w.finish();
}

}  // namespace sprout
