#pragma once
// Where the scenario's local frame (x east, y north, z up, metres) sits on the Earth, so that a
// path can become a mission file a ground station flies. Two sources, never guessed:
//   "geo": {"origin_lat", "origin_lon", "origin_alt_amsl"}: local (0, 0, 0) is that point and the
//       frame is GeographicLib's LocalCartesian (east-north-up tangent plane) there;
//   "geo": "dem": the scenario's x, y are the DEM's own projected coordinates (a DEM placed by its
//       georeference), converted through the DEM's CRS; z is read as metres above mean sea level.
#include <string>

#include "sprout/base/types.hpp"

namespace sprout {

struct GeoOrigin {
  double lat_deg = 0, lon_deg = 0, alt_amsl = 0;
};

struct GeoPoint {
  double lat_deg = 0, lon_deg = 0, alt_amsl = 0;
};

enum class GeoSource { none, origin, dem };

struct GeoSpec {
  GeoSource source = GeoSource::none;
  GeoOrigin origin;     // source == origin
  std::string dem_crs;  // source == dem: the DEM's CRS as WKT (filled by build_derived)
};

// Converts local points to latitude, longitude and altitude AMSL and back (made by
// make_geo_frame, sprout/mission/geo_frame.hpp). to_local is to_geodetic's inverse: a path
// written as a mission or GeoJSON reads back as the same points (path_io.hpp), to rounding.
class GeoFrame {
 public:
  virtual ~GeoFrame() = default;
  virtual GeoPoint to_geodetic(const Vec3& local) const = 0;
  // Throws InputError("geo", ...) when the point cannot be converted.
  virtual Vec3 to_local(const GeoPoint& geodetic) const = 0;
};

}  // namespace sprout
