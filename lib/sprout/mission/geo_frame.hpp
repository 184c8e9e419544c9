#pragma once
// The frame that turns a scenario's local points into latitude, longitude and altitude AMSL, for
// the mission files: GeographicLib's LocalCartesian at "geo"'s origin, or the DEM's own CRS.
#include <memory>

#include "sprout/scenario/geo_reference.hpp"

namespace sprout {

// Throws InputError("geo", ...) when spec.source is none (exporting needs a georeference) or the
// CRS cannot be converted to WGS 84.
std::unique_ptr<GeoFrame> make_geo_frame(const GeoSpec& spec);

}  // namespace sprout
