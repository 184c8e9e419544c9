#pragma once
// Figures checked the way a reader sees them: rendered by a real SVG renderer (rsvg-convert).
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace sprout::test {

// Renders the SVG text to PNG with rsvg-convert; true when it produced a non-empty picture.
inline bool renders(const TempDir& dir, const std::string& svg_text, const std::string& name) {
  const auto svg = dir.write(name + ".svg", svg_text);
  const auto png = dir.file(name + ".png");
  const std::string command =
      "rsvg-convert " + quoted(svg.string()) + " -o " + quoted(png.string()) + " 2>/dev/null";
  return std::system(command.c_str()) == 0 && std::filesystem::exists(png) &&
         std::filesystem::file_size(png) > 1000;
}

}  // namespace sprout::test

namespace sprout::test {

// How many times `needle` occurs in `text`.
inline std::size_t occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// The number of points of the first element with class="css_class" (a polyline), or 0.
inline std::size_t points_of(const std::string& svg, const std::string& css_class) {
  const auto element = svg.find("class=\"" + css_class + "\"");
  if (element == std::string::npos) return 0;
  const auto begin = svg.find("points=\"", element);
  if (begin == std::string::npos) return 0;
  const auto end = svg.find('"', begin + 8);
  const std::string points = svg.substr(begin + 8, end - begin - 8);
  return points.empty() ? 0 : occurrences(points, " ") + 1;
}

// True when no "nan" or "inf" appears anywhere in the text, in any case (a renderer refuses such
// numbers; the figures' own words avoid them).
inline bool no_non_finite(std::string svg) {
  for (char& c : svg) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return svg.find("nan") == std::string::npos && svg.find("inf") == std::string::npos;
}

}  // namespace sprout::test
