#include "sprout/geo_reference.hpp"

#include <ogr_spatialref.h>
#include <GeographicLib/LocalCartesian.hpp>

#include "sprout/input_error.hpp"

namespace sprout {
namespace {

// The tangent plane at the origin. Heights: the origin's altitude AMSL is passed as its height,
// so the result is AMSL to within the geoid's slope over the scenario (centimetres over a few km).
class LocalCartesianFrame : public GeoFrame {
 public:
  explicit LocalCartesianFrame(const GeoOrigin& o) : frame_(o.lat_deg, o.lon_deg, o.alt_amsl) {}
  GeoPoint to_geodetic(const Vec3& p) const override {
    GeoPoint g;
    frame_.Reverse(p.x(), p.y(), p.z(), g.lat_deg, g.lon_deg, g.alt_amsl);
    return g;
  }

 private:
  GeographicLib::LocalCartesian frame_;
};

// Through the DEM's projected CRS to WGS 84 (OGR); z is already AMSL.
class ProjectedFrame : public GeoFrame {
 public:
  explicit ProjectedFrame(const std::string& wkt) {
    if (source_.importFromWkt(wkt.c_str()) != OGRERR_NONE) {
      throw InputError("geo", "the DEM's coordinate system cannot be read");
    }
    target_.SetWellKnownGeogCS("WGS84");
    source_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    target_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // lon, lat
    transform_.reset(OGRCreateCoordinateTransformation(&source_, &target_));
    if (!transform_) {
      throw InputError("geo", "the DEM's coordinate system cannot be converted to WGS 84");
    }
  }
  GeoPoint to_geodetic(const Vec3& p) const override {
    double x = p.x(), y = p.y();
    if (!transform_->Transform(1, &x, &y)) {
      throw InputError("geo", "a path point cannot be converted to latitude and longitude");
    }
    return {y, x, p.z()};
  }

 private:
  OGRSpatialReference source_, target_;
  struct Destroy {
    void operator()(OGRCoordinateTransformation* t) const {
      OGRCoordinateTransformation::DestroyCT(t);
    }
  };
  std::unique_ptr<OGRCoordinateTransformation, Destroy> transform_;
};

}  // namespace

std::unique_ptr<GeoFrame> make_geo_frame(const GeoSpec& spec) {
  switch (spec.source) {
    case GeoSource::origin:
      return std::make_unique<LocalCartesianFrame>(spec.origin);
    case GeoSource::dem:
      return std::make_unique<ProjectedFrame>(spec.dem_crs);
    case GeoSource::none:
      break;
  }
  throw InputError("geo",
                   "is required to export a mission: add \"geo\": {\"origin_lat\", \"origin_lon\", "
                   "\"origin_alt_amsl\"} to the scenario, or \"geo\": \"dem\" for a DEM placed by "
                   "its georeference");
}

}  // namespace sprout
