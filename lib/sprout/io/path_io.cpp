#include "sprout/io/path_io.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sprout/base/input_error.hpp"
#include "sprout/base/text_file.hpp"
#include "sprout/io/path_csv.hpp"
#include "sprout/io/path_geojson.hpp"
#include "sprout/io/path_gpx.hpp"
#include "sprout/path/check_nodes.hpp"

namespace sprout {
namespace {

constexpr std::size_t kMaxPoints = 1000000;
// A million points as JSON or CSV at full precision take under 80 MB.
constexpr std::size_t kMaxPathBytes = 100 * 1024 * 1024;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

nlohmann::json parse_json(const std::string& text, const std::string& name) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and overflow such as 1e999
    throw InputError("path", name + " is not valid JSON: " + e.what());
  }
}

bool has_extension(const std::string& name, const char* extension) {
  std::string lower = std::filesystem::path(name).extension().string();
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == extension;
}

// How a path file is read: by its extension (.gpx, .geojson), else by its first character: '<'
// GPX, '{' or '[' JSON (GeoJSON when its "type" is one of GeoJSON's), anything else CSV.
enum class PathFileFormat { csv, json, geojson, gpx };

PathFileFormat path_file_format(const std::string& name, const std::string& body) {
  if (has_extension(name, ".gpx")) return PathFileFormat::gpx;
  if (has_extension(name, ".geojson")) return PathFileFormat::geojson;
  const std::string first = trim(body.substr(0, 4096)).substr(0, 1);
  if (first == "<") return PathFileFormat::gpx;
  if (first == "{" || first == "[") return PathFileFormat::json;
  return PathFileFormat::csv;
}

const char* format_name(PathFileFormat format) {
  return format == PathFileFormat::gpx ? "GPX" : "GeoJSON";
}

// Latitude, longitude and altitude AMSL to the scenario's x, y, z, through the frame the mission
// files are written with.
Waypoints geodetic_to_local(const std::vector<GeoPoint>& points, PathFileFormat format,
                            const std::string& name, const GeoFrame* frame) {
  if (!frame) {
    throw InputError("path", name + ": a " + std::string(format_name(format)) +
                                 " path needs the scenario's \"geo\" to place its latitudes and "
                                 "longitudes in the scenario's x, y, z: add \"geo\": "
                                 "{\"origin_lat\", \"origin_lon\", \"origin_alt_amsl\"} "
                                 "(docs/missions.md), or give the path as CSV or JSON");
  }
  Waypoints path;
  path.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 p = frame->to_local(points[i]);
    if (!p.allFinite()) {
      throw InputError("path", name + ": point " + std::to_string(i) +
                                   " does not convert to the scenario's x, y, z");
    }
    path.push_back(p);
  }
  return path;
}

Waypoints read_json(const nlohmann::json& doc, const std::string& name) {
  const nlohmann::json* points = doc.is_array() ? &doc : nullptr;
  if (doc.is_object() && doc.contains("path")) points = &doc.at("path");
  if (!points || !points->is_array()) {
    throw InputError("path", name + ": expected a \"path\" array of [x, y, z] points");
  }
  if (points->size() > kMaxPoints) {
    throw InputError("path", name + ": more than 1000000 points (the limit of path points)");
  }
  Waypoints path;
  for (std::size_t i = 0; i < points->size(); ++i) {
    const auto& p = (*points)[i];
    const std::string where = "path[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 3) throw InputError(where, "expected [x, y, z]");
    Vec3 q;
    for (int a = 0; a < 3; ++a) {
      const auto& v = p[static_cast<std::size_t>(a)];
      // A non-number is named by its type: dumping it could print megabytes, or recurse as deep
      // as the user nested it.
      if (!v.is_number())
        throw InputError(where, "expected finite numbers, got " + std::string(v.type_name()));
      if (!std::isfinite(v.get<double>())) {
        throw InputError(where, "expected finite numbers, got " + v.dump());
      }
      q[a] = v.get<double>();
    }
    path.push_back(q);
  }
  return path;
}

}  // namespace

Waypoints parse_path_text(const std::string& text, const std::string& name,
                          std::vector<std::string>* notes, const GeoFrame* frame) {
  // A UTF-8 byte-order mark, as some editors and spreadsheets write, is not part of the text.
  const std::string body = text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
  Waypoints path;
  switch (path_file_format(name, body)) {
    case PathFileFormat::csv:
      path = parse_path_csv(body, name, notes);
      break;
    case PathFileFormat::json: {
      const nlohmann::json doc = parse_json(body, name);
      path = is_geojson(doc) ? geodetic_to_local(parse_path_geojson(doc, name, notes),
                                                 PathFileFormat::geojson, name, frame)
                             : read_json(doc, name);
      break;
    }
    case PathFileFormat::geojson: {
      const nlohmann::json doc = parse_json(body, name);
      if (!is_geojson(doc)) {
        throw InputError("path", name +
                                     ": not GeoJSON: expected an object whose \"type\" is "
                                     "FeatureCollection, Feature or LineString");
      }
      path = geodetic_to_local(parse_path_geojson(doc, name, notes), PathFileFormat::geojson, name,
                               frame);
      break;
    }
    case PathFileFormat::gpx:
      path = geodetic_to_local(parse_path_gpx(body, name, notes), PathFileFormat::gpx, name, frame);
      break;
  }
  if (path.size() < 2) {
    throw InputError("path",
                     name + ": a path needs at least 2 points, got " + std::to_string(path.size()));
  }
  return path;
}

Waypoints read_path_file(const std::filesystem::path& file, std::vector<std::string>* notes,
                         const GeoFrame* frame) {
  const std::string text = read_text_file(file, kMaxPathBytes, "path", "the limit of path files");
  return parse_path_text(text, file.string(), notes, frame);
}

void agl_to_absolute(const Scenario& s, Waypoints& path) {
  for (auto& p : path) p.z() += s.ground(p.x(), p.y());
}

void require_endpoints(const Scenario& s, const Waypoints& path) {
  const double tolerance = 1e-6 * std::max(1.0, (s.bounds.max - s.bounds.min).maxCoeff());
  auto same = [&](const Vec3& a, const Vec3& b) {
    return (a - b).cwiseAbs().maxCoeff() <= tolerance;
  };
  auto fmt = [](const Vec3& p) {
    std::ostringstream o;
    o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return o.str();
  };
  if (!same(path.front(), s.start)) {
    throw InputError("path",
                     "the first point " + fmt(path.front()) + " is not the start " + fmt(s.start));
  }
  if (!same(path.back(), s.target)) {
    throw InputError("path",
                     "the last point " + fmt(path.back()) + " is not the target " + fmt(s.target));
  }
}

void require_check_node_budget(const Scenario& s, const Waypoints& path) {
  double nodes = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    nodes += segment_steps((path[j + 1] - path[j]).norm(), s.evaluation.threat_step) + 1;
  }
  if (!(nodes <= static_cast<double>(kMaxPathCheckNodes))) {
    std::ostringstream o;
    o << "its " << nodes << " check nodes (length / evaluation.threat_step) exceed the limit of "
      << kMaxPathCheckNodes << " check nodes of a path";
    throw InputError("path", o.str());
  }
}

Waypoints straight_path(const Scenario& s, std::size_t count) {
  Waypoints path;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = count > 1 ? static_cast<double>(i) / static_cast<double>(count - 1) : 0.0;
    path.push_back(s.start + t * (s.target - s.start));
  }
  if (count > 0) path.back() = s.target;
  return path;
}

}  // namespace sprout
