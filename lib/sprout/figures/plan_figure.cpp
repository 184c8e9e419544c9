#include "sprout/figures/plan_figure.hpp"

#include <cmath>

#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_convergence.hpp"
#include "sprout/figures/svg_profile.hpp"
#include "sprout/figures/svg_style.hpp"
#include "sprout/figures/svg_top_view.hpp"

namespace sprout {
namespace {

// The page: the top view at the top left, its legend and the convergence panel beside it, the
// profile across the whole width below. Pixels.
constexpr double kFigureWidth = 1180, kFigureHeight = 960;
constexpr double kMargin = 72;  // left of each plot: tick labels and the rotated axis title
const svg::Box kMapArea{kMargin, 70, 640, 540};
constexpr double kSideX = 800;  // the right column: legend, then convergence
const svg::Box kConvergence{kSideX + 60, 392, kFigureWidth - kSideX - 60 - 24, 216};
const svg::Box kProfile{kMargin, 690, kFigureWidth - kMargin - 24, 210};

}  // namespace

std::string plan_figure_svg(const Scenario& scenario, const PlanFigureData& data) {
  using S = svg::LegendEntry::Symbol;
  svg::Writer w(kFigureWidth, kFigureHeight);
  w.text(kFigureWidth / 2, 30, data.title, "text-anchor=\"middle\" font-size=\"17\"");

  // The final path in the first colour; the seed and the seeder's history in the second, so
  // that the convergence panel's line reads as the seed's.
  const std::string path_colour = svg::palette(0), seed_colour = svg::palette(1);
  std::vector<svg::StyledPath> paths{{data.path_label, &data.path, path_colour, false, "path"}};
  if (data.seed) paths.push_back({data.seed_label, &*data.seed, seed_colour, true, "seed"});

  const svg::Box map = svg::top_view_box(scenario, kMapArea);
  svg::draw_panel_title(w, map, "top view");
  const svg::HeightRange heights = svg::draw_top_view(w, map, scenario, paths);

  std::vector<svg::LegendEntry> legend;
  for (const auto& p : paths) legend.push_back({S::line, p.colour, p.label, p.dashed});
  for (auto& e : svg::top_view_symbols(scenario)) legend.push_back(std::move(e));
  for (auto& e : svg::profile_symbols(scenario)) legend.push_back(std::move(e));
  // At most eight lines and the height bar: they end above the convergence panel's title.
  const double below = svg::draw_legend(w, kSideX, kMapArea.y, legend);
  if (scenario.terrain) svg::draw_height_bar(w, kSideX, below + 6, 180, heights);

  // The panel's title, then its own legend, above the plot.
  w.text(kConvergence.x, kConvergence.y - 52, "convergence of the seeder",
         "font-size=\"13\" font-weight=\"bold\"");
  std::vector<svg::LegendEntry> z_legend{
      {S::line, seed_colour, "Z of the seeder's first-ranked path"}};
  if (std::isfinite(data.final_z)) {
    z_legend.push_back(
        {S::line, path_colour, "Z of the path: " + svg::tick_label(data.final_z), true});
  }
  svg::draw_legend(w, kConvergence.x, kConvergence.y - 44, z_legend);
  const std::vector<svg::ConvergenceLine> lines{{&data.history, seed_colour}};
  svg::draw_convergence(w, kConvergence, lines, {data.final_z, path_colour});

  svg::draw_panel_title(w, kProfile, "altitude profile");
  svg::draw_profile(w, kProfile, scenario, paths);
  return w.finish();
}

}  // namespace sprout
