#include "sprout/io/geo_io.hpp"

#include <cmath>

#include "sprout/base/input_error.hpp"
#include "sprout/scenario/gdal_module.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {
namespace {

double required_in(JsonFields& g, const std::string& key, double low, double high) {
  const auto value = g.optional_number(key);
  if (!value) throw InputError(g.child_path(key), "is required");
  if (!(*value >= low && *value <= high)) {
    throw InputError(g.child_path(key), "must be between " + std::to_string(low).substr(0, 6) +
                                            " and " + std::to_string(high).substr(0, 6));
  }
  return *value;
}

}  // namespace

void read_geo(JsonFields& f, GeoSpec& geo) {
  const auto* v = f.member("geo");
  if (!v) return;
  if (v->is_string()) {
    if (v->get<std::string>() != "dem") {
      throw InputError(f.child_path("geo"),
                       "must be an object {origin_lat, origin_lon, origin_alt_amsl} or \"dem\"");
    }
    geo.source = GeoSource::dem;
    return;
  }
  if (!v->is_object()) {
    throw InputError(f.child_path("geo"),
                     "must be an object {origin_lat, origin_lon, origin_alt_amsl} or \"dem\"");
  }
  JsonFields g(*v, f.child_path("geo"));
  geo.source = GeoSource::origin;
  geo.origin.lat_deg = required_in(g, "origin_lat", -90, 90);
  geo.origin.lon_deg = required_in(g, "origin_lon", -180, 180);
  // From the Dead Sea shore to well above any airfield.
  geo.origin.alt_amsl = required_in(g, "origin_alt_amsl", -500, 9000);
  g.reject_unknown();
}

void resolve_geo(GeoSpec& geo, const TerrainSpec& terrain) {
  if (geo.source != GeoSource::dem) return;
  if (terrain.kind != TerrainKind::dem) {
    throw InputError("geo", "\"dem\" needs a DEM terrain (terrain.type \"dem\")");
  }
  if (terrain.dem.cell_size) {
    throw InputError("geo",
                     "\"dem\" needs the DEM placed by its own georeference, but terrain.cell_size "
                     "places it in file order; give \"geo\" an origin instead");
  }
  const DemCrs crs = gdal_operations().read_dem_crs(terrain.dem.file);
  if (!crs.present) {
    throw InputError("geo", "\"dem\": the DEM '" + terrain.dem.file + "' has no CRS");
  }
  if (!crs.projected) {
    throw InputError("geo", "\"dem\": the DEM's CRS is not projected (metres); give an origin");
  }
  geo.dem_crs = crs.wkt;
}

nlohmann::json geo_to_json(const GeoSpec& geo) {
  switch (geo.source) {
    case GeoSource::origin:
      return {{"origin_lat", geo.origin.lat_deg},
              {"origin_lon", geo.origin.lon_deg},
              {"origin_alt_amsl", geo.origin.alt_amsl}};
    case GeoSource::dem:
      return "dem";
    case GeoSource::none:
      break;
  }
  return nullptr;
}

}  // namespace sprout
