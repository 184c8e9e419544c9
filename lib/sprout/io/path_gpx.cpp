#include "sprout/io/path_gpx.hpp"

#include <expat.h>

#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

constexpr std::size_t kMaxGpxPoints = 1000000;
constexpr std::size_t kMaxEleText = 256;  // a number; more is not one

// "trkpt" of "gpx:trkpt": files that prefix GPX's namespace mean the same elements.
std::string local_name(const char* name) {
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

std::string gpx_trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The whole text as one finite number (strtod, as the CSV reader: a subnormal is finite).
bool gpx_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

// The parse's state. expat calls back from C, so nothing may throw through it: the first problem
// is kept and the parser stopped, and the caller throws after XML_Parse returns.
struct GpxReader {
  XML_Parser parser = nullptr;
  std::vector<std::string> open;  // the local names of the open elements, outermost first
  std::string problem;            // "line 12: <trkpt>: lat 'abc' is not a number"
  std::size_t lists = 0;          // track segments and routes seen
  std::size_t waypoints = 0;      // <wpt>, skipped
  std::vector<GeoPoint> points;
  // The point being read.
  GeoPoint point;
  std::string point_element;
  unsigned long point_line = 0;
  bool has_ele = false;
  bool in_ele = false;
  std::string ele;

  unsigned long line() const { return XML_GetCurrentLineNumber(parser); }
  std::string parent() const { return open.empty() ? "" : open.back(); }

  void fail(unsigned long at, const std::string& what) {
    if (!problem.empty()) return;
    problem = "line " + std::to_string(at) + ": " + what;
    XML_StopParser(parser, XML_FALSE);
  }

  void coordinate(const char** attributes, const char* key, double limit, double& out) {
    const char* value = nullptr;
    for (const char** a = attributes; *a; a += 2) {
      if (local_name(a[0]) == key) value = a[1];
    }
    const std::string where = "<" + point_element + "> ";
    if (!value) return fail(line(), where + "has no " + key + " attribute");
    if (!gpx_number(gpx_trim(value), out)) {
      return fail(line(), where + key + " '" + std::string(value).substr(0, 40) +
                              "' is not a finite number");
    }
    if (!(std::fabs(out) <= limit)) {
      return fail(line(), where + key + " " + gpx_trim(value) + " is outside [-" +
                              std::to_string(static_cast<int>(limit)) + ", " +
                              std::to_string(static_cast<int>(limit)) + "]");
    }
  }

  void start(const char* raw, const char** attributes) {
    const std::string name = local_name(raw);
    const std::string up = parent();
    if (open.empty() && name != "gpx") {
      return fail(line(), "the root element is <" + name + ">, not <gpx>");
    }
    if ((name == "trkseg" && up == "trk") || (name == "rte" && up == "gpx")) {
      if (++lists > 1) {
        return fail(line(), "a second track segment or route (<" + name +
                                ">): a path is exactly one <trkseg> or <rte>; keep one in "
                                "the file");
      }
    } else if ((name == "trkpt" && up == "trkseg") || (name == "rtept" && up == "rte")) {
      point = GeoPoint{};
      point_element = name;
      point_line = line();
      has_ele = false;
      coordinate(attributes, "lat", 90, point.lat_deg);
      coordinate(attributes, "lon", 180, point.lon_deg);
    } else if (name == "ele" && (up == "trkpt" || up == "rtept")) {
      if (has_ele) return fail(line(), "<" + up + "> has a second <ele>");
      in_ele = true;
      ele.clear();
    } else if (name == "wpt" && up == "gpx") {
      ++waypoints;
    }
    open.push_back(name);
  }

  void text(const char* s, int length) {
    if (!in_ele) return;
    if (ele.size() + static_cast<std::size_t>(length) > kMaxEleText) {
      return fail(line(), "<ele> is longer than a number");
    }
    ele.append(s, static_cast<std::size_t>(length));
  }

  void end() {
    if (open.empty()) return;
    const std::string name = open.back();
    open.pop_back();
    const std::string up = parent();
    if (name == "ele" && in_ele) {
      in_ele = false;
      has_ele = true;
      if (!gpx_number(gpx_trim(ele), point.alt_amsl)) {
        return fail(line(), "<ele> '" + gpx_trim(ele).substr(0, 40) +
                                "' is not a finite number (metres above mean sea level)");
      }
    } else if ((name == "trkpt" && up == "trkseg") || (name == "rtept" && up == "rte")) {
      if (!has_ele) {
        return fail(point_line, "<" + name +
                                    "> has no <ele>: a path point needs its altitude (metres "
                                    "above mean sea level)");
      }
      if (points.size() == kMaxGpxPoints) {
        return fail(point_line, "more than 1000000 points (the limit of path points)");
      }
      points.push_back(point);
    }
  }
};

void on_start(void* data, const XML_Char* name, const XML_Char** attributes) {
  static_cast<GpxReader*>(data)->start(name, attributes);
}
void on_end(void* data, const XML_Char*) {
  static_cast<GpxReader*>(data)->end();
}
void on_text(void* data, const XML_Char* s, int length) {
  static_cast<GpxReader*>(data)->text(s, length);
}
// A DTD could declare entities that expand without bound; GPX files have none.
void on_doctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  auto* reader = static_cast<GpxReader*>(data);
  reader->fail(reader->line(), "a <!DOCTYPE> is not read (GPX has none)");
}

struct FreeParser {
  void operator()(XML_ParserStruct* p) const { XML_ParserFree(p); }
};

}  // namespace

std::vector<GeoPoint> parse_path_gpx(const std::string& text, const std::string& name,
                                     std::vector<std::string>* notes) {
  if (text.size() > static_cast<std::size_t>(INT_MAX)) {
    throw InputError("path", name + ": too large for a GPX file");
  }
  const std::unique_ptr<XML_ParserStruct, FreeParser> parser(XML_ParserCreate("UTF-8"));
  if (!parser) throw std::bad_alloc();
  GpxReader reader;
  reader.parser = parser.get();
  XML_SetUserData(parser.get(), &reader);
  XML_SetElementHandler(parser.get(), on_start, on_end);
  XML_SetCharacterDataHandler(parser.get(), on_text);
  XML_SetStartDoctypeDeclHandler(parser.get(), on_doctype);
  const XML_Status status =
      XML_Parse(parser.get(), text.data(), static_cast<int>(text.size()), XML_TRUE);
  if (!reader.problem.empty()) throw InputError("path", name + " " + reader.problem);
  if (status != XML_STATUS_OK) {
    throw InputError(
        "path",
        name + " line " + std::to_string(XML_GetCurrentLineNumber(parser.get())) + ", column " +
            std::to_string(XML_GetCurrentColumnNumber(parser.get()) + 1) +
            ": not well-formed GPX (XML): " + XML_ErrorString(XML_GetErrorCode(parser.get())));
  }
  if (reader.lists == 0) {
    throw InputError("path", name +
                                 ": no track segment (<trk><trkseg>) or route (<rte>), the "
                                 "path a GPX file holds");
  }
  if (notes && reader.waypoints > 0) {
    notes->push_back("ignored " + std::to_string(reader.waypoints) +
                     " GPX waypoint(s) (<wpt>): the path is the track segment or route");
  }
  return reader.points;
}

}  // namespace sprout
