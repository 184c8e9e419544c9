// A DEM's projected CRS to WGS 84 through OGR, for mission files of "geo": "dem" scenarios.
#include <ogr_spatialref.h>

#include <memory>
#include <string>

#include "operations.hpp"
#include "sprout/base/input_error.hpp"

namespace sprout::gdal {
namespace {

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
    inverse_.reset(OGRCreateCoordinateTransformation(&target_, &source_));
    if (!transform_ || !inverse_) {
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
  // z is AMSL both ways, as the DEM's heights are.
  Vec3 to_local(const GeoPoint& g) const override {
    double x = g.lon_deg, y = g.lat_deg;
    if (!inverse_->Transform(1, &x, &y)) {
      throw InputError("geo", "a latitude and longitude cannot be converted to the DEM's x, y");
    }
    return {x, y, g.alt_amsl};
  }

 private:
  OGRSpatialReference source_, target_;
  struct Destroy {
    void operator()(OGRCoordinateTransformation* t) const {
      OGRCoordinateTransformation::DestroyCT(t);
    }
  };
  std::unique_ptr<OGRCoordinateTransformation, Destroy> transform_, inverse_;
};

}  // namespace

std::unique_ptr<GeoFrame> make_projected_frame(const std::string& wkt) {
  return std::make_unique<ProjectedFrame>(wkt);
}

}  // namespace sprout::gdal
