#include "sprout/figures/svg_relief.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "sprout/figures/svg_axes.hpp"

namespace sprout::svg {
namespace {

// Height steps of the tint and brightness steps of the hillshade. The raster merges neighbouring
// cells of one colour into one run, so fewer distinct colours make a smaller file; these are
// fine enough that the steps do not show as bands.
constexpr int kHeightLevels = 24;
constexpr double kShadeStep = 0.04;

struct Rgb {
  double r, g, b;
};

// Low ground muted green, through pale khaki and tan, to light grey on the tops: pale enough that
// the coloured paths and the red threats stay the strongest marks on the map.
Rgb tint(double t) {
  static constexpr std::array<std::pair<double, Rgb>, 5> kStops{{{0.00, {150, 186, 136}},
                                                                 {0.30, {196, 208, 152}},
                                                                 {0.55, {222, 206, 158}},
                                                                 {0.80, {196, 168, 132}},
                                                                 {1.00, {232, 226, 218}}}};
  t = std::clamp(t, 0.0, 1.0);
  for (std::size_t k = 1; k < kStops.size(); ++k) {
    if (t <= kStops[k].first) {
      const auto& [t0, c0] = kStops[k - 1];
      const auto& [t1, c1] = kStops[k];
      const double u = (t - t0) / (t1 - t0);
      return {c0.r + u * (c1.r - c0.r), c0.g + u * (c1.g - c0.g), c0.b + u * (c1.b - c0.b)};
    }
  }
  return kStops.back().second;
}

std::uint32_t pack(const Rgb& c) {
  auto channel = [](double v) {
    return static_cast<std::uint32_t>(std::clamp(std::lround(v), 0L, 255L));
  };
  return channel(c.r) << 16 | channel(c.g) << 8 | channel(c.b);
}

std::string hex(std::uint32_t rgb) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%06x", static_cast<unsigned>(rgb));
  return buffer;
}

// The colour of a cell from its height level and quantised brightness.
std::uint32_t cell_colour(int level, double brightness) {
  const Rgb c = tint((level + 0.5) / kHeightLevels);
  // Lit slopes lighten towards white and shaded ones darken, around the flat colour; then the
  // whole layer is washed a little towards white, to keep it behind the paths.
  auto shade = [&](double v) {
    v = brightness >= 1 ? v + (255 - v) * 2 * (brightness - 1) : v * brightness;
    return v + (255 - v) * 0.12;
  };
  return pack({shade(c.r), shade(c.g), shade(c.b)});
}

}  // namespace

HeightRange draw_relief(Writer& w, const Box& plot, const HeightField& terrain, double x0,
                        double x1, double y0, double y1, int cells_across) {
  const int nx = std::max(2, cells_across);
  const int ny = std::max(2, static_cast<int>(std::lround(nx * (y1 - y0) / (x1 - x0))));
  const double dx = (x1 - x0) / nx, dy = (y1 - y0) / ny;
  // Cell heights with a ring of cells outside the window for the gradient. Each is the mean of
  // 3 x 3 points in the cell: a box filter, so that a fine DEM neither aliases nor shows its
  // height steps as stripes in the hillshade.
  const int sx = nx + 2, sy = ny + 2;
  std::vector<double> h(static_cast<std::size_t>(sx) * sy);
  auto at = [&](int i, int j) -> double& {
    return h[static_cast<std::size_t>(j + 1) * sx + i + 1];
  };
  HeightRange range{terrain.max_height(), terrain.min_height()};
  for (int j = -1; j <= ny; ++j) {
    for (int i = -1; i <= nx; ++i) {
      double sum = 0;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          const double v =
              terrain.height(x0 + (i + (a + 0.5) / 3) * dx, y0 + (j + (b + 0.5) / 3) * dy);
          sum += std::isfinite(v) ? v : 0.0;
        }
      }
      at(i, j) = sum / 9;
      if (i >= 0 && i < nx && j >= 0 && j < ny) {
        range.low = std::min(range.low, at(i, j));
        range.high = std::max(range.high, at(i, j));
      }
    }
  }
  const double span = std::max(range.high - range.low, 1e-9);

  // Light from the north-west (azimuth 315 degrees), 45 degrees above the horizon. The gradient
  // is taken across the raster's cells rather than from the interpolant at a point: a 1 m DEM's
  // gradient is noise at the scale of a figure.
  constexpr double kAltitude = std::numbers::pi / 4;
  const double lx = -std::cos(kAltitude) * std::sqrt(0.5),
               ly = std::cos(kAltitude) * std::sqrt(0.5);
  const double lz = std::sin(kAltitude);
  std::map<std::uint32_t, std::string> runs;  // colour -> path data of its cells
  const double cw = plot.w / nx, ch = plot.h / ny;
  std::vector<std::uint32_t> row(nx);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double gx = (at(i + 1, j) - at(i - 1, j)) / (2 * dx);
      const double gy = (at(i, j + 1) - at(i, j - 1)) / (2 * dy);
      // Unit normal (-gx, -gy, 1) / |.| against the light; a flat cell gets lz.
      const double lit = (-gx * lx - gy * ly + lz) / std::sqrt(gx * gx + gy * gy + 1);
      const double brightness = std::clamp(1 + 0.8 * (lit - lz), 0.66, 1.2);  // flat ground: 1
      const int level = std::clamp(static_cast<int>((at(i, j) - range.low) / span * kHeightLevels),
                                   0, kHeightLevels - 1);
      row[i] = cell_colour(level, std::round(brightness / kShadeStep) * kShadeStep);
    }
    // Row j is the j-th from the south: north is up.
    const double top = plot.bottom() - (j + 1) * ch;
    for (int i = 0; i < nx;) {
      int run = 1;
      while (i + run < nx && row[i + run] == row[i]) ++run;
      // A little wider and taller than the cells, so that anti-aliasing leaves no seams (the
      // caller clips the layer to the plot).
      const std::string wide = num(run * cw + 0.4);
      std::string& d = runs[row[i]];
      d.append("M").append(num(plot.x + i * cw)).append(" ").append(num(top));
      d.append("h").append(wide).append("v").append(num(ch + 0.4));
      d.append("h-").append(wide).append("z");
      i += run;
    }
  }
  w.open_group("class=\"relief\"");
  for (const auto& [colour, d] : runs) w.path(d, "fill=\"" + hex(colour) + "\"");
  w.close_group();
  return range;
}

double draw_height_bar(Writer& w, double x, double y, double width, const HeightRange& range) {
  w.text(x, y + 12, "terrain height, m");
  const int steps = 24;
  const double cell = width / steps;
  for (int k = 0; k < steps; ++k) {
    w.rect(Box{x + k * cell, y + 18, cell + 0.4, 10},
           "fill=\"" + hex(cell_colour(k * kHeightLevels / steps, 1.0)) + "\"");
  }
  w.rect(Box{x, y + 18, width, 10}, "fill=\"none\" stroke=\"#888\"");
  w.text(x, y + 42, tick_label(std::round(range.low)));
  w.text(x + width, y + 42, tick_label(std::round(range.high)), "text-anchor=\"end\"");
  return y + 50;
}

}  // namespace sprout::svg
