#pragma once
// The lowest layer of sprout's figures: an SVG document as text, with XML escaping and number
// formatting that never writes "nan" or "inf" (a renderer would reject the whole file).
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "sprout/base/types.hpp"

namespace sprout::svg {

// Text with <, >, &, " and ' replaced by entities, safe in element content and attributes.
std::string escape(std::string_view text);

// x with at most two decimals and no trailing zeros; a non-finite x is written as 0. Callers keep
// non-finite values out of the drawing (gaps, clamping); this is the last line of defence.
std::string num(double x);

// A rectangle in pixels, y down.
struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
  double centre_x() const { return x + w / 2; }
  double centre_y() const { return y + h / 2; }
};

// Points in pixels.
using Points = std::vector<Vec2>;

// An SVG document under construction. `attributes` arguments are raw attribute text such as
// `fill="none" stroke="#444"`, written as given (numbers in them must come from num()).
class Writer {
 public:
  // Starts the document: the root element, sans-serif 12 px text, a white background.
  Writer(double width, double height);

  void text(double x, double y, std::string_view content, std::string_view attributes = "");
  void line(double x1, double y1, double x2, double y2, std::string_view attributes);
  void rect(const Box& box, std::string_view attributes);
  void circle(double cx, double cy, double r, std::string_view attributes);
  // A polyline or polygon of the finite points (non-finite ones are dropped).
  void polyline(const Points& points, std::string_view attributes);
  void polygon(const Points& points, std::string_view attributes);
  void path(std::string_view d, std::string_view attributes);
  // A group; with a clip box, its content is clipped to the box (ids are numbered per document).
  void open_group(std::string_view attributes = "");
  void open_clipped_group(const Box& clip);
  void close_group();
  // A definition (a fill pattern) that elements refer to as url(#id): written the first time
  // that `id` is asked for, so that panels sharing one need not know who drew first.
  void define_once(const std::string& id, std::string_view content);
  // Anything else, written as given.
  std::ostringstream& raw() { return out_; }

  // Closes the document and returns its text.
  std::string finish();

 private:
  std::ostringstream out_;
  int clips_ = 0;
  std::set<std::string> defined_;
};

// "x1,y1 x2,y2 ..." of the finite points.
std::string point_list(const Points& points);

}  // namespace sprout::svg
