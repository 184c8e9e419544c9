#include "sprout/figures/svg_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sprout::svg {

std::vector<double> nice_ticks(double low, double high, int count) {
  if (!std::isfinite(low) || !std::isfinite(high)) return {};
  if (!(high > low)) return {low};
  const double raw = (high - low) / std::max(1, count);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * power;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  // Each tick as k * step, not a running sum, so that rounding errors do not pile up.
  std::vector<double> ticks;
  for (double k = std::ceil(low / step); k * step <= high + 1e-9 * step; ++k) {
    ticks.push_back(k == 0 ? 0.0 : k * step);
  }
  return ticks;
}

std::string tick_label(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, std::fabs(value) >= 1000 ? "%.0f" : "%.4g", value);
  return buffer;
}

Scale Scale::linear(double d0, double d1, double p0, double p1) {
  return Scale(d0, d1, p0, p1, false);
}

Scale Scale::logarithmic(double d0, double d1, double p0, double p1) {
  return Scale(d0, d1, p0, p1, true);
}

double Scale::operator()(double v) const {
  const double a = log_ ? std::log10(d0_) : d0_, b = log_ ? std::log10(d1_) : d1_;
  const double t = log_ ? std::log10(v) : v;
  return p0_ + (p1_ - p0_) * (t - a) / (b - a);
}

std::vector<double> Scale::ticks(int count) const {
  if (!log_) return nice_ticks(d0_, d1_, count);
  std::vector<double> all, decades;
  for (double decade = std::pow(10.0, std::floor(std::log10(d0_))); decade <= d1_; decade *= 10) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double t = m * decade;
      if (t < d0_ * (1 - 1e-12) || t > d1_ * (1 + 1e-12)) continue;
      all.push_back(t);
      if (m == 1.0) decades.push_back(t);
    }
  }
  if (static_cast<int>(all.size()) > 2 * count && decades.size() >= 2) return decades;
  return all;
}

void pad_range(double& low, double& high, double fraction) {
  if (!std::isfinite(low) || !std::isfinite(high) || low > high) low = 0, high = 1;
  if (high - low < 1e-9 * std::max(1.0, std::fabs(high))) {
    const double half = std::max(0.5, std::fabs(low) * 0.01);
    low -= half;
    high += half;
  }
  const double pad = fraction * (high - low);
  low -= pad;
  high += pad;
}

namespace {

std::vector<double> ticks_of(const Scale& scale, int count, bool integer) {
  if (count <= 0) return {};
  std::vector<double> ticks = scale.ticks(count);
  if (integer) {
    std::erase_if(ticks, [](double t) { return std::fabs(t - std::round(t)) > 1e-6; });
    for (double& t : ticks) t = std::round(t);
  }
  return ticks;
}

}  // namespace

void draw_axes(Writer& w, const Box& plot, const Scale& x, const Scale& y, const AxesSpec& spec) {
  const std::string tick_style = "stroke=\"#444\"";
  for (double t : ticks_of(x, spec.x_ticks, spec.integer_x)) {
    const double px = x(t);
    w.line(px, plot.bottom(), px, plot.bottom() + 5, tick_style);
    w.text(px, plot.bottom() + 18, tick_label(t), "text-anchor=\"middle\"");
  }
  for (double t : ticks_of(y, spec.y_ticks, false)) {
    const double py = y(t);
    w.line(plot.x - 5, py, plot.x, py, tick_style);
    w.text(plot.x - 8, py + 4, tick_label(t), "text-anchor=\"end\"");
  }
  w.rect(plot, "fill=\"none\" stroke=\"#444\"");
  if (!spec.x_title.empty()) {
    w.text(plot.centre_x(), plot.bottom() + 36, spec.x_title, "text-anchor=\"middle\"");
  }
  if (!spec.y_title.empty()) {
    // Rotated along the left edge, clear of tick labels of up to five characters.
    const double tx = plot.x - 50, ty = plot.centre_y();
    w.text(tx, ty, spec.y_title,
           "text-anchor=\"middle\" transform=\"rotate(-90 " + num(tx) + " " + num(ty) + ")\"");
  }
}

void draw_grid(Writer& w, const Box& plot, const Scale& x, const Scale& y, const AxesSpec& spec) {
  for (double t : ticks_of(x, spec.x_ticks, spec.integer_x))
    w.line(x(t), plot.y, x(t), plot.bottom(), "stroke=\"#e4e4e4\"");
  for (double t : ticks_of(y, spec.y_ticks, false))
    w.line(plot.x, y(t), plot.right(), y(t), "stroke=\"#e4e4e4\"");
}

void draw_panel_title(Writer& w, const Box& plot, const std::string& title) {
  w.text(plot.x, plot.y - 8, title, "font-size=\"13\" font-weight=\"bold\"");
}

}  // namespace sprout::svg
