#pragma once
// Axes of sprout's figures: linear or logarithmic scales from data to pixels, "nice" ticks, and
// the frame, tick marks, labels and titles of a plot box.
#include <string>
#include <vector>

#include "sprout/figures/svg_writer.hpp"

namespace sprout::svg {

// Ticks at 1, 2 or 5 times a power of ten, about `count` of them across [low, high].
std::vector<double> nice_ticks(double low, double high, int count);

// A tick label: integers for large values, four significant digits otherwise.
std::string tick_label(double value);

// Maps the data interval [d0, d1] onto the pixel interval [p0, p1] (p1 < p0 for a y axis, whose
// pixels grow downwards). A logarithmic scale needs 0 < d0 < d1.
class Scale {
 public:
  static Scale linear(double d0, double d1, double p0, double p1);
  static Scale logarithmic(double d0, double d1, double p0, double p1);

  double operator()(double v) const;
  bool logarithmic() const { return log_; }
  double low() const { return d0_; }
  double high() const { return d1_; }
  // About `count` nice ticks inside the interval; on a log scale 1-2-5 of each decade (only the
  // decades when that would be crowded).
  std::vector<double> ticks(int count) const;

 private:
  Scale(double d0, double d1, double p0, double p1, bool log)
      : d0_(d0), d1_(d1), p0_(p0), p1_(p1), log_(log) {}
  double d0_, d1_, p0_, p1_;
  bool log_;
};

// [low, high] widened by `fraction` of its width at both ends, and to a non-empty interval when
// low == high (or the values are non-finite: then [0, 1]).
void pad_range(double& low, double& high, double fraction);

// The frame of the plot box, tick marks and labels along the bottom (x) and left (y) edges, and
// the axis titles.
struct AxesSpec {
  std::string x_title, y_title;
  int x_ticks = 6, y_ticks = 6;  // about how many; 0: none (an axis with nothing on it)
  bool integer_x = false;        // x counts something (iterations): whole-number ticks only
};
void draw_axes(Writer& w, const Box& plot, const Scale& x, const Scale& y, const AxesSpec& spec);
// Light lines across the plot box at the ticks of draw_axes; drawn before the data, beneath it.
void draw_grid(Writer& w, const Box& plot, const Scale& x, const Scale& y, const AxesSpec& spec);

// A panel title, left-aligned above the plot box.
void draw_panel_title(Writer& w, const Box& plot, const std::string& title);

}  // namespace sprout::svg
