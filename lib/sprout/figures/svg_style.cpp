#include "sprout/figures/svg_style.hpp"

#include <algorithm>

namespace sprout::svg {

const char* palette(std::size_t i) {
  static const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                   "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return kColours[i % (sizeof kColours / sizeof kColours[0])];
}

std::string cylinder_hatch(Writer& w) {
  w.define_once("cylinder-hatch",
                std::string("<pattern id=\"cylinder-hatch\" width=\"6\" height=\"6\" "
                            "patternUnits=\"userSpaceOnUse\" patternTransform=\"rotate(45)\">"
                            "<rect width=\"6\" height=\"6\" fill=\"") +
                    kHardFill +
                    "\" fill-opacity=\"0.2\"/><rect width=\"2.5\" height=\"6\" fill=\"" +
                    kHardFill + "\" fill-opacity=\"0.85\"/></pattern>");
  return "url(#cylinder-hatch)";
}

void draw_path_line(Writer& w, const Points& pixels, const StyledPath& style) {
  // The halo is solid even under a dashed path: the gaps then read as white, not as terrain.
  w.polyline(pixels,
             "fill=\"none\" stroke=\"white\" stroke-opacity=\"0.8\" stroke-width=\"4.5\" "
             "stroke-linejoin=\"round\" stroke-linecap=\"round\"");
  w.polyline(pixels, "class=\"" + style.css_class + "\" fill=\"none\" stroke=\"" + style.colour +
                         "\" stroke-width=\"2.2\" stroke-linejoin=\"round\"" +
                         (style.dashed ? " stroke-dasharray=\"7 4\"" : ""));
}

double draw_text_block(Writer& w, double x, double y, const std::vector<std::string>& lines,
                       std::size_t columns, std::string_view attributes) {
  constexpr double kLine = 16;
  for (const auto& text : lines) {
    // Greedy wrapping: a word longer than the line gets a line of its own.
    std::string row;
    std::size_t at = 0;
    while (at < text.size()) {
      const std::size_t space = std::min(text.find(' ', at), text.size());
      const std::string word = text.substr(at, space - at);
      if (!row.empty() && row.size() + 1 + word.size() > columns) {
        w.text(x, y, row, attributes);
        y += kLine;
        row.clear();
      }
      row += (row.empty() ? "" : " ") + word;
      at = space + 1;
    }
    w.text(x, y, row, attributes);
    y += kLine;
  }
  return y;
}

double draw_legend(Writer& w, double x, double y, const std::vector<LegendEntry>& entries) {
  constexpr double kLine = 19;
  for (const auto& e : entries) {
    const double cy = y + kLine / 2;
    const std::string colour = e.colour;
    switch (e.symbol) {
      case LegendEntry::Symbol::line:
        w.line(x, cy, x + 26, cy,
               "stroke=\"" + colour + "\" stroke-width=\"2.5\"" +
                   (e.dashed ? " stroke-dasharray=\"7 4\"" : ""));
        break;
      case LegendEntry::Symbol::disc:
        w.circle(x + 13, cy, 6, "fill=\"" + colour + "\" fill-opacity=\"" + num(e.opacity) + "\"");
        break;
      case LegendEntry::Symbol::hatched_disc:
        w.circle(
            x + 13, cy, 6,
            "fill=\"" + cylinder_hatch(w) + "\" stroke=\"" + colour + "\" stroke-width=\"1.5\"");
        break;
      case LegendEntry::Symbol::ring:
        w.circle(x + 13, cy, 6,
                 "fill=\"none\" stroke=\"" + colour + "\"" +
                     (e.dashed ? " stroke-dasharray=\"3 2\"" : ""));
        break;
      case LegendEntry::Symbol::square:
        w.rect(Box{x + 8, cy - 5, 10, 10}, "fill=\"" + colour + "\"");
        break;
      case LegendEntry::Symbol::band:
        w.rect(Box{x, cy - 6, 26, 12},
               "fill=\"" + colour + "\" fill-opacity=\"" + num(e.opacity) + "\"");
        break;
    }
    w.text(x + 34, cy + 4, e.label);
    y += kLine;
  }
  return y;
}

}  // namespace sprout::svg
