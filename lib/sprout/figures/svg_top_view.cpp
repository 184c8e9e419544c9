#include "sprout/figures/svg_top_view.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/figures/svg_axes.hpp"

namespace sprout::svg {
namespace {

// Raster cells across the map: fine enough to show hills of a 1 km box, and with runs of equal
// colour merged the relief stays a few hundred kB.
constexpr int kReliefCells = 160;

}  // namespace

Box top_view_box(const Scenario& sc, const Box& available) {
  const double wx = sc.bounds.max.x() - sc.bounds.min.x();
  const double wy = sc.bounds.max.y() - sc.bounds.min.y();
  const double scale = std::min(available.w / wx, available.h / wy);
  return Box{available.x, available.y, scale * wx, scale * wy};
}

HeightRange draw_top_view(Writer& w, const Box& plot, const Scenario& sc,
                          const std::vector<StyledPath>& paths) {
  const double x0 = sc.bounds.min.x(), x1 = sc.bounds.max.x();
  const double y0 = sc.bounds.min.y(), y1 = sc.bounds.max.y();
  const Scale sx = Scale::linear(x0, x1, plot.x, plot.right());
  const Scale sy = Scale::linear(y0, y1, plot.bottom(), plot.y);  // north up
  const double metre = plot.w / (x1 - x0);
  auto pixels = [&](const Waypoints& path) {
    Points p;
    p.reserve(path.size());
    for (const auto& q : path) p.emplace_back(sx(q.x()), sy(q.y()));
    return p;
  };

  HeightRange range;
  w.open_clipped_group(plot);
  if (sc.terrain) {
    range = draw_relief(w, plot, *sc.terrain, x0, x1, y0, y1, kReliefCells);
  } else {
    w.rect(plot, "fill=\"#f4f4f0\"");
  }
  // A sphere's circles are its horizontal section through the centre, a cylinder's its own: the
  // widest extent of each zone seen from above.
  w.open_group("class=\"threats\"");
  for (const auto& z : sc.zones) {
    const double cx = sx(z.center.x()), cy = sy(z.center.y());
    w.circle(cx, cy, z.radii.danger * metre,
             std::string("class=\"threat-danger\" fill=\"") + kDangerFill + "\" fill-opacity=\"" +
                 num(kDangerOpacity) + "\" stroke=\"" + kDangerStroke +
                 "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"");
    w.circle(cx, cy, z.radii.hard * metre,
             std::string("class=\"threat-hard\" fill=\"") + kHardFill + "\" fill-opacity=\"" +
                 num(kHardOpacity) + "\" stroke=\"" + kHardFill + "\"");
  }
  w.close_group();
  for (const auto& path : paths) {
    if (path.points) draw_path_line(w, pixels(*path.points), path);
  }
  w.circle(sx(sc.start.x()), sy(sc.start.y()), 6,
           std::string("class=\"start\" fill=\"") + kStartColour + "\" stroke=\"white\"");
  w.rect(Box{sx(sc.target.x()) - 5.5, sy(sc.target.y()) - 5.5, 11, 11},
         std::string("class=\"target\" fill=\"") + kTargetColour + "\" stroke=\"white\"");
  w.close_group();
  draw_axes(w, plot, sx, sy, AxesSpec{"x (east), m", "y (north), m", 6, 6});
  return range;
}

std::vector<LegendEntry> top_view_symbols(const Scenario& sc) {
  using S = LegendEntry::Symbol;
  std::vector<LegendEntry> entries{{S::disc, kStartColour, "start", false, 1.0},
                                   {S::square, kTargetColour, "target", false, 1.0}};
  if (!sc.zones.empty()) {
    entries.push_back({S::disc, kHardFill, "threat: hard radius", false, kHardOpacity});
    entries.push_back({S::ring, kDangerStroke, "threat: danger radius", true, 1.0});
  }
  return entries;
}

}  // namespace sprout::svg
