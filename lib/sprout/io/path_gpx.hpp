#pragma once
// A path as GPX (1.0 or 1.1), the exchange format of GPS receivers and route planners: the
// points of the file's one track segment (<trk><trkseg><trkpt>) or one route (<rte><rtept>),
// each with "lat" and "lon" attributes (degrees WGS 84) and an <ele> (metres above mean sea
// level, as GPX has it). Read with expat, the XML parser GDAL itself uses.
#include <string>
#include <vector>

#include "sprout/scenario/geo_reference.hpp"

namespace sprout {

// The points, in order. Throws InputError("path", ...) naming the file (`name`), the line and
// the element: XML that is not well-formed, a root other than <gpx>, a <!DOCTYPE>, no track
// segment or route or more than one, a point without lat, lon or <ele>, a value that is not a
// finite number or is off the Earth's ranges, more than 1,000,000 points. `notes` (may be null)
// receives what was skipped: waypoints (<wpt>), which are not a path.
std::vector<GeoPoint> parse_path_gpx(const std::string& text, const std::string& name,
                                     std::vector<std::string>* notes);

}  // namespace sprout
