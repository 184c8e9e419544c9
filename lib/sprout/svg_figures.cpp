#include "sprout/svg_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace sprout {
namespace {

constexpr double kWidth = 820, kHeight = 560;
constexpr double kLeft = 80, kRight = 180, kTop = 50, kBottom = 60;  // plot margins

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", x);
  return buffer;
}

std::string label_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, std::fabs(x) >= 1000 ? "%.0f" : "%.4g", x);
  return buffer;
}

// Ticks at 1, 2 or 5 times a power of ten, about `count` of them across [low, high].
std::vector<double> nice_ticks(double low, double high, int count) {
  std::vector<double> ticks;
  if (!(high > low)) return {low};
  const double raw = (high - low) / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  for (double t = std::ceil(low / step) * step; t <= high + 1e-9 * step; t += step)
    ticks.push_back(t);
  return ticks;
}

std::string header(double width, double height, const std::string& title) {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\" "
    << "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << width / 2 << "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">"
    << escape(title) << "</text>\n";
  return s.str();
}

void legend(std::ostringstream& s, double x, double y, const std::string& label, const char* colour,
            bool dashed) {
  s << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 24) << "\" y2=\""
    << num(y) << "\" stroke=\"" << colour << "\" stroke-width=\"2.5\""
    << (dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>\n<text x=\"" << num(x + 30) << "\" y=\""
    << num(y + 4) << "\">" << escape(label) << "</text>\n";
}

}  // namespace

const char* series_colour(std::size_t i) {
  static const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                   "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return kColours[i % (sizeof kColours / sizeof kColours[0])];
}

std::string convergence_svg(const std::string& title, const std::vector<Series>& series) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  std::size_t length = 1;
  for (const auto& s : series) {
    length = std::max(length, s.values.size());
    for (double v : s.values) {
      if (!std::isfinite(v)) continue;
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  if (!std::isfinite(low)) low = 0, high = 1;
  if (high - low < 1e-9 * std::max(1.0, std::fabs(high)))
    high = low + std::max(1.0, std::fabs(low) * 0.01);
  // Costs of rival planners can differ tenfold: a log axis keeps the close ones apart.
  const bool logarithmic = low > 0 && high / low > 4;
  auto axis = [&](double v) { return logarithmic ? std::log10(v) : v; };
  double a_low = axis(low), a_high = axis(high);
  const double pad = 0.05 * (a_high - a_low);
  a_low -= pad;
  a_high += pad;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto px = [&](double i) { return kLeft + plot_w * (length > 1 ? i / (length - 1.0) : 0.5); };
  auto py = [&](double v) { return kTop + plot_h * (1 - (axis(v) - a_low) / (a_high - a_low)); };
  std::vector<double> ticks;
  if (logarithmic) {
    for (double decade = std::pow(10.0, std::floor(a_low)); decade <= std::pow(10.0, a_high);
         decade *= 10) {
      for (double m : {1.0, 2.0, 5.0}) {
        const double t = m * decade;
        if (axis(t) >= a_low && axis(t) <= a_high) ticks.push_back(t);
      }
    }
  } else {
    ticks = nice_ticks(a_low, a_high, 6);
  }

  std::ostringstream s;
  s << header(kWidth, kHeight, title);
  s << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plot_w << "\" height=\""
    << plot_h << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : ticks) {
    s << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + plot_w << "\" y1=\"" << num(py(t))
      << "\" y2=\"" << num(py(t)) << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 6 << "\" y=\""
      << num(py(t) + 4) << "\" text-anchor=\"end\">" << label_number(t) << "</text>\n";
  }
  for (double t : nice_ticks(1, static_cast<double>(length), 8)) {
    s << "<text x=\"" << num(px(t - 1)) << "\" y=\"" << kTop + plot_h + 18
      << "\" text-anchor=\"middle\">" << label_number(t) << "</text>\n";
  }
  s << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << kHeight - 18
    << "\" text-anchor=\"middle\">iteration</text>\n<text x=\"18\" y=\"" << kTop + plot_h / 2
    << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " << kTop + plot_h / 2
    << ")\">best Z" << (logarithmic ? " (log scale)" : "") << "</text>\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::string points;
    auto flush = [&] {
      if (points.empty()) return;
      s << "<polyline fill=\"none\" stroke=\"" << series_colour(k)
        << "\" stroke-width=\"2\" points=\"" << points << "\"/>\n";
      points.clear();
    };
    for (std::size_t i = 0; i < series[k].values.size(); ++i) {
      const double v = series[k].values[i];
      if (!std::isfinite(v)) {
        flush();
        continue;
      }
      points += num(px(static_cast<double>(i))) + "," + num(py(v)) + " ";
    }
    flush();
    legend(s, kWidth - kRight + 16, kTop + 14 + 20.0 * static_cast<double>(k), series[k].label,
           series_colour(k), false);
  }
  s << "</svg>\n";
  return s.str();
}

std::string top_view_svg(const std::string& title, const Scenario& sc,
                         const std::vector<LabelledPath>& paths) {
  const double x0 = sc.bounds.min.x(), x1 = sc.bounds.max.x();
  const double y0 = sc.bounds.min.y(), y1 = sc.bounds.max.y();
  const double plot_h = kHeight - kTop - kBottom;
  const double scale = std::min((kWidth - kLeft - kRight) / (x1 - x0), plot_h / (y1 - y0));
  const double plot_w = scale * (x1 - x0);
  auto px = [&](double x) { return kLeft + (x - x0) * scale; };
  auto py = [&](double y) { return kTop + plot_h - (y - y0) * scale; };  // north up

  std::ostringstream s;
  s << header(kWidth, kHeight, title);
  if (sc.terrain) {
    // Height bands on a coarse raster: about 120 cells across, grey from dark (low) to light.
    const int nx = 120;
    const int ny = std::max(1, static_cast<int>(std::lround(nx * (y1 - y0) / (x1 - x0))));
    const double lo = sc.terrain->min_height(), hi = std::max(sc.terrain->max_height(), lo + 1e-9);
    const double cw = plot_w / nx, ch = scale * (y1 - y0) / ny;
    // Neighbouring cells of one band along a row merge into one rectangle, which keeps the file
    // small (a tenth of one rectangle per cell).
    auto band_at = [&](int i, int j) {
      const double x = x0 + (i + 0.5) * (x1 - x0) / nx, y = y0 + (j + 0.5) * (y1 - y0) / ny;
      const double t = (sc.terrain->height(x, y) - lo) / (hi - lo);
      return std::clamp(static_cast<int>(t * 8), 0, 7);  // 8 bands, like contours
    };
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx;) {
        const int band = band_at(i, j);
        int run = 1;
        while (i + run < nx && band_at(i + run, j) == band) ++run;
        const int g = 150 + band * 13;
        s << "<rect x=\"" << num(kLeft + i * cw) << "\" y=\"" << num(kTop + plot_h - (j + 1) * ch)
          << "\" width=\"" << num(run * cw + 0.3) << "\" height=\"" << num(ch + 0.3)
          << "\" fill=\"rgb(" << g << "," << g + 8 << "," << g - 10 << ")\"/>\n";
        i += run;
      }
    }
  }
  s << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << num(plot_w) << "\" height=\""
    << num(plot_h) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : nice_ticks(x0, x1, 6)) {
    s << "<text x=\"" << num(px(t)) << "\" y=\"" << kTop + plot_h + 18
      << "\" text-anchor=\"middle\">" << label_number(t) << "</text>\n";
  }
  for (double t : nice_ticks(y0, y1, 6)) {
    s << "<text x=\"" << kLeft - 6 << "\" y=\"" << num(py(t) + 4) << "\" text-anchor=\"end\">"
      << label_number(t) << "</text>\n";
  }
  for (const auto& z : sc.zones) {
    s << "<circle cx=\"" << num(px(z.center.x())) << "\" cy=\"" << num(py(z.center.y()))
      << "\" r=\"" << num(z.radii.danger * scale)
      << "\" fill=\"#f4a582\" fill-opacity=\"0.25\" stroke=\"#d6604d\" stroke-dasharray=\"4 3\"/>\n"
      << "<circle cx=\"" << num(px(z.center.x())) << "\" cy=\"" << num(py(z.center.y()))
      << "\" r=\"" << num(z.radii.hard * scale) << "\" fill=\"#b2182b\" fill-opacity=\"0.6\"/>\n";
  }
  for (std::size_t k = 0; k < paths.size(); ++k) {
    std::string points;
    for (const auto& p : paths[k].path) points += num(px(p.x())) + "," + num(py(p.y())) + " ";
    s << "<polyline fill=\"none\" stroke=\"" << series_colour(k) << "\" stroke-width=\"2\""
      << (paths[k].dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"" << points << "\"/>\n";
    legend(s, kWidth - kRight + 16, kTop + 14 + 20.0 * static_cast<double>(k), paths[k].label,
           series_colour(k), paths[k].dashed);
  }
  const double ly = kTop + 14 + 20.0 * static_cast<double>(paths.size()) + 10;
  s << "<circle cx=\"" << num(px(sc.start.x())) << "\" cy=\"" << num(py(sc.start.y()))
    << "\" r=\"5\" fill=\"#1a9850\"/>\n<rect x=\"" << num(px(sc.target.x()) - 5) << "\" y=\""
    << num(py(sc.target.y()) - 5) << "\" width=\"10\" height=\"10\" fill=\"#000\"/>\n"
    << "<text x=\"" << kWidth - kRight + 16 << "\" y=\"" << num(ly)
    << "\">start (green), target (black)</text>\n<text x=\"" << kWidth - kRight + 16 << "\" y=\""
    << num(ly + 18) << "\">threat: hard radius (dark),</text>\n<text x=\"" << kWidth - kRight + 16
    << "\" y=\"" << num(ly + 34) << "\">danger radius (dashed)</text>\n</svg>\n";
  return s.str();
}

}  // namespace sprout
