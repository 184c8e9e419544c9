#include "sprout/io/path_geojson.hpp"

#include <array>
#include <cmath>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxGeojsonPoints = 1000000;
constexpr std::array<const char*, 9> kGeojsonTypes = {
    "Feature",         "FeatureCollection", "Point",        "MultiPoint",        "LineString",
    "MultiLineString", "Polygon",           "MultiPolygon", "GeometryCollection"};

std::string type_of(const json& object) {
  const auto t = object.find("type");
  return t != object.end() && t->is_string() ? t->get<std::string>() : "";
}

// "features[0].geometry", or "the document" for the top level, for messages.
std::string element_name(const std::string& where) {
  return where.empty() ? "the document" : where;
}

std::string child_of(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

struct LineStrings {
  std::vector<std::pair<const json*, std::string>> found;  // coordinates, and where
  std::vector<std::string> skipped;                        // "a Point at features[1].geometry"
};

// Walks a GeoJSON object down to its geometries: every LineString is a candidate path.
void collect_lines(const json& object, const std::string& where, const std::string& name,
                   LineStrings& lines) {
  const std::string type = object.is_object() ? type_of(object) : "";
  if (type.empty()) {
    throw InputError(
        "path", name + ": " + element_name(where) + ": expected a GeoJSON object with a \"type\"");
  }
  if (type == "FeatureCollection") {
    const auto f = object.find("features");
    if (f == object.end() || !f->is_array()) {
      throw InputError("path", name + ": " + element_name(where) +
                                   ": a FeatureCollection needs a \"features\" array");
    }
    for (std::size_t i = 0; i < f->size(); ++i) {
      collect_lines((*f)[i], child_of(where, "features[" + std::to_string(i) + "]"), name, lines);
    }
  } else if (type == "Feature") {
    const auto g = object.find("geometry");
    if (g == object.end() || g->is_null()) {
      lines.skipped.push_back("a Feature without geometry at " + element_name(where));
    } else {
      collect_lines(*g, child_of(where, "geometry"), name, lines);
    }
  } else if (type == "LineString") {
    const auto c = object.find("coordinates");
    if (c == object.end() || !c->is_array()) {
      throw InputError("path", name + ": " + element_name(where) +
                                   ": a LineString needs a \"coordinates\" array");
    }
    lines.found.emplace_back(&*c, child_of(where, "coordinates"));
  } else {
    lines.skipped.push_back("a " + type + " at " + element_name(where));
  }
}

// RFC 7946 has no "crs": coordinates are WGS 84. The 2008 format's "crs" is accepted only when it
// names that same datum as longitude, latitude (OGC CRS84, as QGIS and GDAL write).
void require_wgs84(const json& doc, const std::string& name) {
  const auto crs = doc.find("crs");
  if (crs == doc.end() || crs->is_null()) return;
  const std::string text = crs->dump();
  if (text.find("CRS84") != std::string::npos || text.find("crs84") != std::string::npos) return;
  throw InputError("path", name +
                               ": crs: only WGS 84 longitude, latitude (CRS84, RFC 7946) is "
                               "read; convert the file to it");
}

GeoPoint geojson_position(const json& p, const std::string& where, const std::string& name) {
  if (!p.is_array() || p.size() != 3) {
    const std::string got =
        p.is_array() ? std::to_string(p.size()) + " values" : std::string(p.type_name());
    throw InputError("path", name + ": " + where +
                                 ": expected [lon, lat, alt] (alt in metres above mean sea "
                                 "level), got " +
                                 got);
  }
  std::array<double, 3> v{};
  for (std::size_t a = 0; a < 3; ++a) {
    if (!p[a].is_number() || !std::isfinite(p[a].get<double>())) {
      throw InputError("path", name + ": " + where + ": expected finite numbers [lon, lat, alt]");
    }
    v[a] = p[a].get<double>();
  }
  if (!(std::fabs(v[0]) <= 180) || !(std::fabs(v[1]) <= 90)) {
    throw InputError("path", name + ": " + where +
                                 ": longitude must be within [-180, 180] and latitude within "
                                 "[-90, 90] (GeoJSON positions are [lon, lat, alt])");
  }
  return {v[1], v[0], v[2]};
}

}  // namespace

bool is_geojson(const json& doc) {
  if (!doc.is_object()) return false;
  const std::string type = type_of(doc);
  for (const char* t : kGeojsonTypes) {
    if (type == t) return true;
  }
  return false;
}

std::vector<GeoPoint> parse_path_geojson(const json& doc, const std::string& name,
                                         std::vector<std::string>* notes) {
  require_wgs84(doc, name);
  LineStrings lines;
  collect_lines(doc, "", name, lines);
  if (lines.found.empty()) {
    std::string found = lines.skipped.empty() ? "nothing" : lines.skipped.front();
    if (lines.skipped.size() > 1)
      found += " and " + std::to_string(lines.skipped.size() - 1) + " more";
    throw InputError("path", name + ": no LineString, the path's geometry (found " + found + ")");
  }
  if (lines.found.size() > 1) {
    throw InputError("path", name + ": " + std::to_string(lines.found.size()) + " LineStrings (" +
                                 lines.found[0].second + ", " + lines.found[1].second +
                                 (lines.found.size() > 2 ? ", ..." : "") +
                                 "); a path is exactly one: keep one in the file");
  }
  const json& coordinates = *lines.found.front().first;
  const std::string& where = lines.found.front().second;
  if (coordinates.size() > kMaxGeojsonPoints) {
    throw InputError(
        "path", name + ": " + where + ": more than 1000000 positions (the limit of path points)");
  }
  std::vector<GeoPoint> points;
  points.reserve(coordinates.size());
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    points.push_back(geojson_position(coordinates[i], where + "[" + std::to_string(i) + "]", name));
  }
  if (notes && !lines.skipped.empty()) {
    std::string text = "ignored " + std::to_string(lines.skipped.size()) + " GeoJSON geometr" +
                       (lines.skipped.size() == 1 ? "y" : "ies") +
                       " beside the path's LineString: " + lines.skipped.front();
    if (lines.skipped.size() > 1) text += ", ...";
    notes->push_back(text);
  }
  return points;
}

}  // namespace sprout
