#include "sprout/mission/geo_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include "sprout/base/input_error.hpp"
#include "sprout/scenario/gdal_module.hpp"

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
  Vec3 to_local(const GeoPoint& g) const override {
    Vec3 p;
    frame_.Forward(g.lat_deg, g.lon_deg, g.alt_amsl, p.x(), p.y(), p.z());
    return p;
  }

 private:
  GeographicLib::LocalCartesian frame_;
};

}  // namespace

std::unique_ptr<GeoFrame> make_geo_frame(const GeoSpec& spec) {
  switch (spec.source) {
    case GeoSource::origin:
      return std::make_unique<LocalCartesianFrame>(spec.origin);
    case GeoSource::dem:
      return gdal_operations().make_projected_frame(spec.dem_crs);
    case GeoSource::none:
      break;
  }
  throw InputError("geo",
                   "is required to export a mission: add \"geo\": {\"origin_lat\", \"origin_lon\", "
                   "\"origin_alt_amsl\"} to the scenario, or \"geo\": \"dem\" for a DEM placed by "
                   "its georeference");
}

}  // namespace sprout
