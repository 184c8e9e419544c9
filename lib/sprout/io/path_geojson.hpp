#pragma once
// A path as GeoJSON (RFC 7946), the way `--geojson` writes it and GIS tools do: one LineString
// of [lon, lat, alt] positions (degrees WGS 84, metres above mean sea level), given bare, as a
// Feature's geometry, or as the geometry of one Feature of a FeatureCollection.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "sprout/scenario/geo_reference.hpp"

namespace sprout {

// An object whose "type" is one of GeoJSON's (Feature, FeatureCollection, LineString, Point,
// ...): how a path JSON (which has "path") and GeoJSON are told apart.
bool is_geojson(const nlohmann::json& doc);

// The LineString's positions. Throws InputError("path", ...) naming the file (`name`) and the
// element (such as features[0].geometry.coordinates[4]): no LineString or more than one, a
// position that is not 3 finite numbers or is off the Earth's ranges, a "crs" other than WGS 84,
// more than 1,000,000 positions. `notes` (may be null) receives the geometries that were
// skipped (a Point beside the LineString).
std::vector<GeoPoint> parse_path_geojson(const nlohmann::json& doc, const std::string& name,
                                         std::vector<std::string>* notes);

}  // namespace sprout
