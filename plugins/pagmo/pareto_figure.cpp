#include "sprout/pagmo/pareto_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sprout/figures/svg_axes.hpp"
#include "sprout/figures/svg_writer.hpp"

namespace sprout::pagmo_adapter {
namespace {

constexpr double kPanelW = 300, kPanelH = 230;         // one panel's plot area
constexpr double kGapX = 90, kGapY = 80;               // room for the axis labels around it
constexpr double kLeft = 80, kTop = 60, kLegend = 60;  // page margins; legend band at the bottom
constexpr int kColumns = 3;

// sprout's own SVG helpers (lib/sprout/svg_*.hpp): escaping, finite numbers, 1-2-5 ticks.
using svg::escape;
using svg::num;
using svg::tick_label;

std::vector<double> ticks(double low, double high, int count) {
  return svg::nice_ticks(low, high, count);
}

struct Range {
  double low, high;
};

Range range_of(const std::vector<std::vector<double>>& points, std::size_t k) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& p : points) {
    if (!std::isfinite(p[k])) continue;
    low = std::min(low, p[k]);
    high = std::max(high, p[k]);
  }
  if (!std::isfinite(low)) return {0, 1};
  // A flat objective (one member, or all equal) still gets an axis of some width.
  if (high - low < 1e-9 * std::max(1.0, std::fabs(high))) {
    const double pad = std::max(1.0, 0.05 * std::fabs(low));
    return {low - pad, high + pad};
  }
  const double pad = 0.06 * (high - low);
  return {low - pad, high + pad};
}

void panel(std::ostringstream& s, double x0, double y0, const std::string& name_x,
           const std::string& name_y, Range rx, Range ry,
           const std::vector<std::vector<double>>& points, std::size_t a, std::size_t b,
           const std::vector<MarkedMember>& marked) {
  auto px = [&](double v) { return x0 + kPanelW * (v - rx.low) / (rx.high - rx.low); };
  auto py = [&](double v) { return y0 + kPanelH * (1 - (v - ry.low) / (ry.high - ry.low)); };
  s << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << kPanelW << "\" height=\""
    << kPanelH << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : ticks(rx.low, rx.high, 4)) {
    s << "<line x1=\"" << num(px(t)) << "\" x2=\"" << num(px(t)) << "\" y1=\"" << num(y0)
      << "\" y2=\"" << num(y0 + kPanelH) << "\" stroke=\"#eee\"/>\n<text x=\"" << num(px(t))
      << "\" y=\"" << num(y0 + kPanelH + 15) << "\" text-anchor=\"middle\">" << tick_label(t)
      << "</text>\n";
  }
  for (double t : ticks(ry.low, ry.high, 4)) {
    s << "<line x1=\"" << num(x0) << "\" x2=\"" << num(x0 + kPanelW) << "\" y1=\"" << num(py(t))
      << "\" y2=\"" << num(py(t)) << "\" stroke=\"#eee\"/>\n<text x=\"" << num(x0 - 5) << "\" y=\""
      << num(py(t) + 4) << "\" text-anchor=\"end\">" << tick_label(t) << "</text>\n";
  }
  s << "<text x=\"" << num(x0 + kPanelW / 2) << "\" y=\"" << num(y0 + kPanelH + 34)
    << "\" text-anchor=\"middle\">" << escape(name_x) << "</text>\n<text x=\"" << num(x0 - 52)
    << "\" y=\"" << num(y0 + kPanelH / 2) << "\" text-anchor=\"middle\" transform=\"rotate(-90 "
    << num(x0 - 52) << " " << num(y0 + kPanelH / 2) << ")\">" << escape(name_y) << "</text>\n";
  for (const auto& p : points) {
    if (!std::isfinite(p[a]) || !std::isfinite(p[b])) continue;
    s << "<circle cx=\"" << num(px(p[a])) << "\" cy=\"" << num(py(p[b]))
      << "\" r=\"3\" fill=\"#888\" fill-opacity=\"0.7\"/>\n";
  }
  // Marked members last, on top, as rings so that two on one point both show.
  for (std::size_t k = 0; k < marked.size(); ++k) {
    const auto& p = points[marked[k].index];
    s << "<circle cx=\"" << num(px(p[a])) << "\" cy=\"" << num(py(p[b])) << "\" r=\""
      << num(5.5 + 2.5 * static_cast<double>(marked.size() - 1 - k)) << "\" fill=\"none\" stroke=\""
      << marked[k].colour << "\" stroke-width=\"2.2\"/>\n";
  }
}

}  // namespace

std::string pairwise_scatter_svg(const std::string& title, const std::vector<std::string>& names,
                                 const std::vector<std::vector<double>>& points,
                                 const std::vector<MarkedMember>& marked) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) pairs.emplace_back(a, b);
  }
  const std::size_t rows = std::max<std::size_t>(1, (pairs.size() + kColumns - 1) / kColumns);
  const double width = kLeft + kColumns * (kPanelW + kGapX);
  const double height = kTop + static_cast<double>(rows) * (kPanelH + kGapY) + kLegend;
  std::vector<Range> ranges;
  for (std::size_t k = 0; k < names.size(); ++k) ranges.push_back(range_of(points, k));

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
       "fill=\"white\"/>\n<text x=\""
    << width / 2 << "\" y=\"30\" text-anchor=\"middle\" font-size=\"16\">" << escape(title)
    << "</text>\n";
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const double x0 = kLeft + static_cast<double>(p % kColumns) * (kPanelW + kGapX);
    const double y0 = kTop + static_cast<double>(p / kColumns) * (kPanelH + kGapY);
    const auto [a, b] = pairs[p];
    panel(s, x0, y0, names[a], names[b], ranges[a], ranges[b], points, a, b, marked);
  }
  // Legend: the front's members, then each marked one.
  const double ly = height - kLegend + 22;
  double lx = kLeft;
  s << "<circle cx=\"" << num(lx) << "\" cy=\"" << num(ly) << "\" r=\"3\" fill=\"#888\"/>\n"
    << "<text x=\"" << num(lx + 10) << "\" y=\"" << num(ly + 4) << "\">front member ("
    << points.size() << ")</text>\n";
  lx += 170;
  for (const auto& m : marked) {
    s << "<circle cx=\"" << num(lx) << "\" cy=\"" << num(ly) << "\" r=\"6\" fill=\"none\" stroke=\""
      << m.colour << "\" stroke-width=\"2.2\"/>\n<text x=\"" << num(lx + 12) << "\" y=\""
      << num(ly + 4) << "\">" << escape(m.label) << "</text>\n";
    lx += 30 + 7.0 * static_cast<double>(m.label.size());
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace sprout::pagmo_adapter
