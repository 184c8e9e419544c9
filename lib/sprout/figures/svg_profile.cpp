#include "sprout/figures/svg_profile.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_section.hpp"

namespace sprout::svg {
namespace {

constexpr const char* kGroundFill = "#cdb999";
constexpr const char* kGroundLine = "#8c7355";
constexpr const char* kBandFill = "#3a78c2";
constexpr double kBandOpacity = 0.08;
constexpr const char* kBandLine = "#3a6aa5";

}  // namespace

void draw_profile(Writer& w, const Box& plot, const Scenario& sc,
                  const std::vector<StyledPath>& paths) {
  const Waypoints empty;
  const Waypoints& main = paths.empty() || !paths[0].points ? empty : *paths[0].points;
  double length = 0, low = sc.bounds.min.z(), high = sc.bounds.max.z();
  for (const auto& p : paths) {
    if (!p.points || p.points->empty()) continue;
    length = std::max(length, distances(*p.points).back());
    for (const auto& q : *p.points) {
      if (!std::isfinite(q.z())) continue;
      low = std::min(low, q.z());
      high = std::max(high, q.z());
    }
  }
  const double step = std::max(1.0, length / 800);
  const std::vector<Station> under = stations(main, step);
  std::vector<double> ground(under.size());
  for (std::size_t k = 0; k < under.size(); ++k) {
    ground[k] = sc.ground(under[k].x, under[k].y);
    low = std::min(low, ground[k]);
  }
  // The other paths (the seed) fly over other ground, and often further: each gets the line of
  // its own ground to its end, so that no path runs on past the terrain drawn.
  // (distance flown, ground height) beneath path p, for p >= 1.
  std::vector<std::vector<std::pair<double, double>>> ground_of(paths.size());
  for (std::size_t p = 1; p < paths.size(); ++p) {
    if (!paths[p].points) continue;
    for (const auto& st : stations(*paths[p].points, step)) {
      ground_of[p].emplace_back(st.s, sc.ground(st.x, st.y));
      low = std::min(low, ground_of[p].back().second);
    }
  }
  const bool terrain_band = sc.altitude.reference == AltitudeReference::terrain;
  if (!terrain_band) high = std::max(high, sc.altitude.max);
  if (!(length > 0)) length = 1;
  pad_range(low, high, 0.0);
  high += 0.05 * (high - low);  // headroom above the ceiling line
  const Scale sx = Scale::linear(0, length, plot.x, plot.right());
  const Scale sy = Scale::linear(low, high, plot.bottom(), plot.y);
  auto clamp_y = [&](double z) { return sy(std::clamp(z, low - 1, high + 1)); };
  const AxesSpec axes{"distance flown along the path, horizontal (x-y), m", "altitude z, m", 8, 5};

  w.open_group("class=\"profile\"");
  draw_grid(w, plot, sx, sy, axes);
  w.open_clipped_group(plot);
  // The altitude band: flat lines for absolute altitudes, following the ground for altitudes
  // above the terrain.
  Points band_low, band_high;
  if (terrain_band) {
    for (std::size_t k = 0; k < under.size(); ++k) {
      band_low.emplace_back(sx(under[k].s), clamp_y(ground[k] + sc.altitude.min));
      band_high.emplace_back(sx(under[k].s), clamp_y(ground[k] + sc.altitude.max));
    }
  } else {
    band_low = {{plot.x, clamp_y(sc.altitude.min)}, {plot.right(), clamp_y(sc.altitude.min)}};
    band_high = {{plot.x, clamp_y(sc.altitude.max)}, {plot.right(), clamp_y(sc.altitude.max)}};
  }
  Points band = band_low;
  band.insert(band.end(), band_high.rbegin(), band_high.rend());
  w.polygon(band, std::string("fill=\"") + kBandFill + "\" fill-opacity=\"" + num(kBandOpacity) +
                      "\" stroke=\"none\"");

  // Threat zones cut by the vertical section: danger radius light, hard radius dark (hatched for
  // a cylinder). One polygon per stretch of stations inside the zone: its top edge forwards, its
  // bottom edge back. A sphere's section is bounded by chords, a cylinder's by its flat bottom
  // and top: a rectangle.
  for (const auto& z : sc.zones) {
    const bool cylinder = z.shape == ThreatShape::cylinder;
    const std::string shape_class =
        std::string("class=\"") + (cylinder ? "section-cylinder" : "section-sphere") + "\" ";
    const std::string hard_fill =
        cylinder
            ? "fill=\"" + cylinder_hatch(w) + "\" stroke=\"" + kHardFill + "\""
            : std::string("fill=\"") + kHardFill + "\" fill-opacity=\"" + num(kHardOpacity) + "\"";
    for (const bool hard : {false, true}) {
      const double r = hard ? z.radii.hard : z.radii.danger;
      Points top, bottom;
      auto flush = [&] {
        if (top.size() >= 2) {
          Points shape = top;
          shape.insert(shape.end(), bottom.rbegin(), bottom.rend());
          w.polygon(
              shape,
              shape_class + (hard ? hard_fill
                                  : std::string("fill=\"") + kDangerFill + "\" fill-opacity=\"" +
                                        num(2 * kDangerOpacity) + "\" stroke=\"" + kDangerStroke +
                                        "\" stroke-width=\"0.8\" stroke-dasharray=\"5 3\""));
        }
        top.clear();
        bottom.clear();
      };
      for (const auto& st : under) {
        double lo = 0, hi = 0;
        if (!zone_section(z, r, std::hypot(st.x - z.center.x(), st.y - z.center.y()), lo, hi)) {
          flush();
          continue;
        }
        top.emplace_back(sx(st.s), clamp_y(hi));
        bottom.emplace_back(sx(st.s), clamp_y(lo));
      }
      flush();
    }
  }

  // The ground, filled down to the bottom of the plot.
  if (!under.empty()) {
    Points line;
    for (std::size_t k = 0; k < under.size(); ++k) {
      line.emplace_back(sx(under[k].s), clamp_y(ground[k]));
    }
    Points area = line;
    area.emplace_back(line.back().x(), plot.bottom() + 1);
    area.emplace_back(line.front().x(), plot.bottom() + 1);
    w.polygon(area, std::string("class=\"ground\" fill=\"") + kGroundFill + "\" stroke=\"none\"");
    w.polyline(line,
               std::string("class=\"ground-line\" fill=\"none\" stroke=\"") + kGroundLine + "\"");
  }
  for (std::size_t p = 1; p < paths.size(); ++p) {
    if (ground_of[p].empty()) continue;
    Points line;
    for (const auto& at : ground_of[p]) line.emplace_back(sx(at.first), clamp_y(at.second));
    w.polyline(line, "class=\"" + paths[p].css_class + "-ground\" fill=\"none\" stroke=\"" +
                         paths[p].colour + "\" stroke-width=\"1\" stroke-dasharray=\"2 3\"");
  }
  const std::string band_line = std::string("fill=\"none\" stroke=\"") + kBandLine +
                                "\" stroke-width=\"1.2\" stroke-dasharray=\"8 4\"";
  w.polyline(band_low, band_line);
  w.polyline(band_high, band_line);

  // The paths, last first, so that the first (the final path) is drawn on top.
  for (auto p = paths.rbegin(); p != paths.rend(); ++p) {
    if (!p->points) continue;
    const std::vector<double> s = distances(*p->points);
    Points line;
    for (std::size_t i = 0; i < s.size(); ++i) {
      line.emplace_back(sx(s[i]), clamp_y((*p->points)[i].z()));
    }
    StyledPath style = *p;
    style.css_class += "-profile";
    draw_path_line(w, line, style);
  }
  w.close_group();
  draw_axes(w, plot, sx, sy, axes);
  w.close_group();
}

std::vector<LegendEntry> profile_symbols(const Scenario& sc) {
  using S = LegendEntry::Symbol;
  const bool terrain_band = sc.altitude.reference == AltitudeReference::terrain;
  return {{S::band, kGroundFill,
           sc.terrain ? "terrain under the path" : "ground: z = 0 (no terrain)", false, 1.0},
          {S::band, kBandFill,
           std::string("altitude band") + (terrain_band ? " above terrain" : "") + " [" +
               tick_label(sc.altitude.min) + ", " + tick_label(sc.altitude.max) + "] m",
           false, 0.25}};
}

}  // namespace sprout::svg
