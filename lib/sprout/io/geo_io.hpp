#pragma once
// The scenario's optional "geo" field (see geo_reference.hpp and docs/scenario-format.md).
#include <nlohmann/json.hpp>

#include "sprout/io/json_fields.hpp"
#include "sprout/scenario/geo_reference.hpp"

namespace sprout {

struct TerrainSpec;

// Reads "geo" when present: an object {origin_lat, origin_lon, origin_alt_amsl} or the string
// "dem". Throws InputError naming the field.
void read_geo(JsonFields& fields, GeoSpec& geo);

// For "geo": "dem", reads the DEM's CRS into geo.dem_crs; refuses a DEM placed in file order
// (terrain.cell_size), one without a CRS, and a geographic CRS. No-op for other sources.
void resolve_geo(GeoSpec& geo, const TerrainSpec& terrain);

// The field as read (null for none).
nlohmann::json geo_to_json(const GeoSpec& geo);

}  // namespace sprout
