#pragma once
// What the figures share beyond geometry: the colour cycle, the threat and marker colours, paths
// as they are drawn, and the legend that explains them.
#include <cstddef>
#include <string>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/figures/svg_writer.hpp"

namespace sprout::svg {

// A fixed, colour-blind-friendly cycle (Okabe-Ito), blue first.
const char* palette(std::size_t i);

// Threats: hard radius filled, danger radius outlined (the same in the top view and the profile).
inline constexpr const char* kHardFill = "#b2182b";
inline constexpr double kHardOpacity = 0.55;
inline constexpr const char* kDangerStroke = "#b2182b";
inline constexpr const char* kDangerFill = "#f4a582";
inline constexpr double kDangerOpacity = 0.18;
// A cylinder's hard radius is hatched, a sphere's filled: seen from above both are disks, and in
// the profile a cylinder's section is its whole height where a sphere's is a chord.
// The fill (url(#...)) of a cylinder's hard zone, defined in the document on first use.
std::string cylinder_hatch(Writer& w);
inline constexpr const char* kStartColour = "#1a9850";
inline constexpr const char* kTargetColour = "#000000";

// A path as a figure draws it. `css_class` marks its element (tests count them).
struct StyledPath {
  std::string label;
  const Waypoints* points = nullptr;
  std::string colour;
  bool dashed = false;
  std::string css_class = "path";
  // The top view names how the path clears each threat disk it crosses under or over ("passes
  // 120 m under"); every path's such stretches are drawn lighter, labelled or not.
  bool label_clearance = false;
};

// A path line with a thin white halo beneath, so that it stands out on the relief and on the
// threat circles without a heavy stroke.
void draw_path_line(Writer& w, const Points& pixels, const StyledPath& style);

// One line of a legend: its symbol and its text.
struct LegendEntry {
  enum class Symbol { line, disc, hatched_disc, ring, square, band };
  Symbol symbol = Symbol::line;
  std::string colour;
  std::string label;
  bool dashed = false;   // line, ring
  double opacity = 1.0;  // disc, band
};

// Lines of text one under another from (x, y), the baseline of the first, each wrapped at
// spaces to at most `columns` characters; returns the y below the last.
double draw_text_block(Writer& w, double x, double y, const std::vector<std::string>& lines,
                       std::size_t columns, std::string_view attributes = "");

// Entries one under another (a hatched disc needs the writer's cylinder_hatch) from (x, y), the
// top-left corner; returns the y below the last one.
double draw_legend(Writer& w, double x, double y, const std::vector<LegendEntry>& entries);

}  // namespace sprout::svg
