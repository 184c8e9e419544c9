#include "sprout/figures/plan_figure.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_clearance.hpp"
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
// The convergence panel ends level with the map; it starts lower when the legend is long.
constexpr double kConvergenceTop = 392, kConvergenceMinHeight = 150;
constexpr std::size_t kDetailColumns = 56;  // characters of 12 px text across the right column
const svg::Box kProfile{kMargin, 690, kFigureWidth - kMargin - 24, 210};

void draw_convergence_panel(svg::Writer& w, double top, const PlanFigureData& data,
                            const std::string& path_colour, const std::string& seed_colour) {
  using S = svg::LegendEntry::Symbol;
  const double bottom = kMapArea.y + kMapArea.h - 2;
  const double y = std::min(std::max(kConvergenceTop, top), bottom - kConvergenceMinHeight);
  const svg::Box box{kSideX + 60, y, kFigureWidth - kSideX - 60 - 24, bottom - y};
  // The panel's title, then its own legend, above the plot.
  w.text(box.x, box.y - 52, "convergence of the seeder", "font-size=\"13\" font-weight=\"bold\"");
  std::vector<svg::LegendEntry> z_legend{
      {S::line, seed_colour, "Z of the seeder's first-ranked path"}};
  if (std::isfinite(data.final_z)) {
    z_legend.push_back(
        {S::line, path_colour, "Z of the path: " + svg::tick_label(data.final_z), true});
  }
  svg::draw_legend(w, box.x, box.y - 44, z_legend);
  const std::vector<svg::ConvergenceLine> lines{{&data.history, seed_colour}};
  svg::draw_convergence(w, box, lines, {data.final_z, path_colour});
}

}  // namespace

std::string plan_figure_svg(const Scenario& scenario, const PlanFigureData& data) {
  using S = svg::LegendEntry::Symbol;
  svg::Writer w(kFigureWidth, kFigureHeight);
  w.text(kFigureWidth / 2, 30, data.title, "text-anchor=\"middle\" font-size=\"17\"");
  if (!data.caption.empty()) {
    w.text(kFigureWidth / 2, 50, data.caption,
           "class=\"caption\" text-anchor=\"middle\" font-size=\"13\" fill=\"#333\"");
  }

  // The final path in the first colour; the seed and the seeder's history in the second, so
  // that the convergence panel's line reads as the seed's.
  const std::string path_colour = svg::palette(0), seed_colour = svg::palette(1);
  std::vector<svg::StyledPath> paths{
      {data.path_label, &data.path, path_colour, false, "path", true}};
  if (data.seed) paths.push_back({data.seed_label, &*data.seed, seed_colour, true, "seed"});

  const svg::Box map = svg::top_view_box(scenario, kMapArea);
  svg::draw_panel_title(w, map, "top view");
  const svg::HeightRange heights = svg::draw_top_view(w, map, scenario, paths);

  std::vector<svg::LegendEntry> legend;
  for (const auto& p : paths) legend.push_back({S::line, p.colour, p.label, p.dashed});
  const bool lighter = std::any_of(paths.begin(), paths.end(), [&](const svg::StyledPath& p) {
    return svg::clears_some_disk(scenario.zones, *p.points);
  });
  if (lighter) legend.push_back(svg::clear_stretch_legend());
  for (auto& e : svg::top_view_symbols(scenario)) legend.push_back(std::move(e));
  for (auto& e : svg::profile_symbols(scenario)) legend.push_back(std::move(e));
  if (data.seed) legend.push_back({S::line, seed_colour, "terrain under the seed (profile)", true});
  double below = svg::draw_legend(w, kSideX, kMapArea.y, legend);
  if (scenario.terrain) below = svg::draw_height_bar(w, kSideX, below + 6, 180, heights);

  // An evaluation has no history: its figure leaves the panel out (the caption has its Z) and
  // writes its details there.
  if (!data.history.empty()) {
    draw_convergence_panel(w, below + 70, data, path_colour, seed_colour);
  } else {
    svg::draw_text_block(w, kSideX, below + 30, data.details, kDetailColumns,
                         "class=\"details\" fill=\"#333\"");
  }

  svg::draw_panel_title(w, kProfile, "altitude profile");
  svg::draw_profile(w, kProfile, scenario, paths);
  return w.finish();
}

}  // namespace sprout
