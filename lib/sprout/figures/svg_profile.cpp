#include "sprout/figures/svg_profile.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/figures/svg_axes.hpp"

namespace sprout::svg {
namespace {

constexpr const char* kGroundFill = "#cdb999";
constexpr const char* kGroundLine = "#8c7355";
constexpr const char* kBandFill = "#3a78c2";
constexpr double kBandOpacity = 0.08;
constexpr const char* kBandLine = "#3a6aa5";

// A point of the vertical section under a path: the horizontal distance flown to it, and where
// it is.
struct Station {
  double s;
  double x, y;
};

// Horizontal distance flown at each waypoint, from 0 at the first.
std::vector<double> distances(const Waypoints& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    s[i] = s[i - 1] + std::hypot(path[i].x() - path[i - 1].x(), path[i].y() - path[i - 1].y());
  }
  return s;
}

// Stations along the path no further apart than `step`, so that the terrain and the threat
// sections between waypoints are resolved.
std::vector<Station> stations(const Waypoints& path, double step) {
  std::vector<Station> out;
  if (path.empty()) return out;
  const std::vector<double> s = distances(path);
  out.push_back({0, path[0].x(), path[0].y()});
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double length = s[i] - s[i - 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 1; k <= pieces; ++k) {
      const double u = static_cast<double>(k) / pieces;
      const Vec3 p = path[i - 1] + u * (path[i] - path[i - 1]);
      out.push_back({s[i - 1] + u * length, p.x(), p.y()});
    }
  }
  return out;
}

// The vertical extent [lo, hi] of a zone of radius r at horizontal distance d from its axis, or
// false where the section misses it.
bool section(const ThreatZone& z, double r, double d, double& lo, double& hi) {
  if (d >= r) return false;
  if (z.shape == ThreatShape::sphere) {
    const double half = std::sqrt(r * r - d * d);
    lo = z.center.z() - half;
    hi = z.center.z() + half;
  } else {
    lo = z.z_min;
    hi = z.z_max;
  }
  return true;
}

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
  const std::vector<Station> under = stations(main, std::max(1.0, length / 800));
  std::vector<double> ground(under.size());
  for (std::size_t k = 0; k < under.size(); ++k) {
    ground[k] = sc.ground(under[k].x, under[k].y);
    low = std::min(low, ground[k]);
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

  // Threat zones cut by the vertical section: danger radius light, hard radius dark. One polygon
  // per stretch of stations inside the zone: its top edge forwards, its bottom edge back.
  for (const auto& z : sc.zones) {
    for (const bool hard : {false, true}) {
      const double r = hard ? z.radii.hard : z.radii.danger;
      Points top, bottom;
      auto flush = [&] {
        if (top.size() >= 2) {
          Points shape = top;
          shape.insert(shape.end(), bottom.rbegin(), bottom.rend());
          w.polygon(shape, hard ? std::string("fill=\"") + kHardFill + "\" fill-opacity=\"" +
                                      num(kHardOpacity) + "\""
                                : std::string("fill=\"") + kDangerFill + "\" fill-opacity=\"" +
                                      num(2 * kDangerOpacity) + "\" stroke=\"" + kDangerStroke +
                                      "\" stroke-width=\"0.8\" stroke-dasharray=\"5 3\"");
        }
        top.clear();
        bottom.clear();
      };
      for (const auto& st : under) {
        double lo = 0, hi = 0;
        if (!section(z, r, std::hypot(st.x - z.center.x(), st.y - z.center.y()), lo, hi)) {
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
    w.polyline(line, std::string("fill=\"none\" stroke=\"") + kGroundLine + "\"");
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
