#include "sprout/figures/svg_writer.hpp"

#include <cmath>
#include <cstdio>

namespace sprout::svg {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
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
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double x) {
  if (!std::isfinite(x)) x = 0;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", x);
  // Trailing zeros cost bytes in figures with tens of thousands of numbers.
  std::string s = buffer;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string point_list(const Points& points) {
  std::string s;
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    if (!s.empty()) s += ' ';
    s += num(p.x()) + "," + num(p.y());
  }
  return s;
}

Writer::Writer(double width, double height) {
  out_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
       << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
       << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
       << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

void Writer::text(double x, double y, std::string_view content, std::string_view attributes) {
  out_ << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\"";
  if (!attributes.empty()) out_ << " " << attributes;
  out_ << ">" << escape(content) << "</text>\n";
}

void Writer::line(double x1, double y1, double x2, double y2, std::string_view attributes) {
  out_ << "<line x1=\"" << num(x1) << "\" y1=\"" << num(y1) << "\" x2=\"" << num(x2) << "\" y2=\""
       << num(y2) << "\" " << attributes << "/>\n";
}

void Writer::rect(const Box& b, std::string_view attributes) {
  out_ << "<rect x=\"" << num(b.x) << "\" y=\"" << num(b.y) << "\" width=\"" << num(b.w)
       << "\" height=\"" << num(b.h) << "\" " << attributes << "/>\n";
}

void Writer::circle(double cx, double cy, double r, std::string_view attributes) {
  out_ << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(cy) << "\" r=\"" << num(r) << "\" "
       << attributes << "/>\n";
}

void Writer::polyline(const Points& points, std::string_view attributes) {
  out_ << "<polyline " << attributes << " points=\"" << point_list(points) << "\"/>\n";
}

void Writer::polygon(const Points& points, std::string_view attributes) {
  out_ << "<polygon " << attributes << " points=\"" << point_list(points) << "\"/>\n";
}

void Writer::path(std::string_view d, std::string_view attributes) {
  out_ << "<path " << attributes << " d=\"" << d << "\"/>\n";
}

void Writer::open_group(std::string_view attributes) {
  out_ << "<g";
  if (!attributes.empty()) out_ << " " << attributes;
  out_ << ">\n";
}

void Writer::open_clipped_group(const Box& clip) {
  const std::string id = "clip" + std::to_string(++clips_);
  out_ << "<clipPath id=\"" << id << "\"><rect x=\"" << num(clip.x) << "\" y=\"" << num(clip.y)
       << "\" width=\"" << num(clip.w) << "\" height=\"" << num(clip.h) << "\"/></clipPath>\n"
       << "<g clip-path=\"url(#" << id << ")\">\n";
}

void Writer::close_group() {
  out_ << "</g>\n";
}

void Writer::define_once(const std::string& id, std::string_view content) {
  if (!defined_.insert(id).second) return;
  out_ << "<defs>" << content << "</defs>\n";
}

std::string Writer::finish() {
  out_ << "</svg>\n";
  return out_.str();
}

}  // namespace sprout::svg
