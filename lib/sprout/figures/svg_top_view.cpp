#include "sprout/figures/svg_top_view.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_clearance.hpp"
#include "sprout/figures/svg_section.hpp"

namespace sprout::svg {
namespace {

// Raster cells across the map: fine enough to show hills of a 1 km box, and with runs of equal
// colour merged the relief stays a few hundred kB.
constexpr int kReliefCells = 160;
// The clearance labels' 11 px text: about this wide a character, this tall a line.
constexpr double kLabelCharWidth = 6.0, kLabelLine = 13;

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
  // widest extent of each zone seen from above. A cylinder's hard disk is hatched and outlined.
  w.open_group("class=\"threats\"");
  for (const auto& z : sc.zones) {
    const double cx = sx(z.center.x()), cy = sy(z.center.y());
    const bool cylinder = z.shape == ThreatShape::cylinder;
    const std::string shape = cylinder ? " cylinder" : " sphere";
    w.circle(cx, cy, z.radii.danger * metre,
             "class=\"threat-danger" + shape + "\" fill=\"" + kDangerFill + "\" fill-opacity=\"" +
                 num(kDangerOpacity) + "\" stroke=\"" + kDangerStroke +
                 "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"");
    w.circle(cx, cy, z.radii.hard * metre,
             cylinder
                 ? "class=\"threat-hard" + shape + "\" fill=\"" + cylinder_hatch(w) +
                       "\" stroke=\"" + kHardFill + "\" stroke-width=\"1.8\""
                 : "class=\"threat-hard" + shape + "\" fill=\"" + kHardFill + "\" fill-opacity=\"" +
                       num(kHardOpacity) + "\" stroke=\"" + kHardFill + "\"");
  }
  w.close_group();
  // Where a path is inside a disk but under or over the zone, a dashed white veil over it makes
  // it lighter there; the labels go on top of everything.
  std::vector<std::pair<Vec2, std::string>> labels;
  for (const auto& path : paths) {
    if (!path.points || path.points->empty()) continue;
    draw_path_line(w, pixels(*path.points), path);
    const double length = distances(*path.points).back();
    const std::vector<Station> along = stations(*path.points, std::max(1.0, length / 800));
    for (const auto& c : clear_stretches(sc.zones, along)) {
      Points stretch;
      for (std::size_t i = c.first; i <= c.last; ++i) {
        stretch.emplace_back(sx(along[i].x), sy(along[i].y));
      }
      w.polyline(stretch, "class=\"" + path.css_class +
                              "-clear\" fill=\"none\" stroke=\"white\" stroke-opacity=\"0.7\" "
                              "stroke-width=\"2.6\" stroke-dasharray=\"4 3\"");
      if (path.label_clearance)
        labels.emplace_back(stretch[stretch.size() / 2], clearance_label(c));
    }
  }
  w.circle(sx(sc.start.x()), sy(sc.start.y()), 6,
           std::string("class=\"start\" fill=\"") + kStartColour + "\" stroke=\"white\"");
  w.rect(Box{sx(sc.target.x()) - 5.5, sy(sc.target.y()) - 5.5, 11, 11},
         std::string("class=\"target\" fill=\"") + kTargetColour + "\" stroke=\"white\"");
  // Labels above their stretch's middle, moved down a line at a time past the ones already placed
  // (stretches of neighbouring threats are often side by side).
  std::vector<Box> placed;
  for (const auto& [at, text] : labels) {
    const double width = kLabelCharWidth * static_cast<double>(text.size());
    Box box{at.x() - width / 2, at.y() - 9 - kLabelLine, width, kLabelLine};
    auto overlaps = [&](const Box& b) {
      return b.x < box.right() && box.x < b.right() && b.y < box.bottom() && box.y < b.bottom();
    };
    for (int tries = 0; tries < 8 && std::any_of(placed.begin(), placed.end(), overlaps); ++tries) {
      box.y += kLabelLine;
    }
    placed.push_back(box);
    w.text(at.x(), box.bottom(), text,
           "class=\"clearance\" text-anchor=\"middle\" font-size=\"11\" paint-order=\"stroke\" "
           "stroke=\"white\" stroke-width=\"3\" stroke-linejoin=\"round\"");
  }
  w.close_group();
  draw_axes(w, plot, sx, sy, AxesSpec{"x (east), m", "y (north), m", 6, 6});
  return range;
}

std::vector<LegendEntry> top_view_symbols(const Scenario& sc) {
  using S = LegendEntry::Symbol;
  std::vector<LegendEntry> entries{{S::disc, kStartColour, "start", false, 1.0},
                                   {S::square, kTargetColour, "target", false, 1.0}};
  auto any = [&](ThreatShape shape) {
    return std::any_of(sc.zones.begin(), sc.zones.end(),
                       [&](const ThreatZone& z) { return z.shape == shape; });
  };
  const bool spheres = any(ThreatShape::sphere), cylinders = any(ThreatShape::cylinder);
  // The shape is named only when both are there: the paper's scenarios have spheres alone.
  if (spheres) {
    entries.push_back({S::disc, kHardFill,
                       cylinders ? "sphere: hard radius" : "threat: hard radius", false,
                       kHardOpacity});
  }
  if (cylinders) {
    entries.push_back({S::hatched_disc, kHardFill, "cylinder: hard radius", false, 1.0});
  }
  if (spheres || cylinders) {
    entries.push_back({S::ring, kDangerStroke, "threat: danger radius", true, 1.0});
  }
  return entries;
}

}  // namespace sprout::svg
