#pragma once
// Reading a path a user hands to `sprout eval`: CSV (columns x, y, z named by a header in any
// order, or headerless x,y,z; path_csv.hpp), a result JSON with a "path" array of [x, y, z], or,
// for a scenario with "geo", a GPX track or route (path_gpx.hpp) or a GeoJSON LineString
// (path_geojson.hpp) converted to x, y, z with the frame the mission files are written with.
#include <filesystem>
#include <string>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/geo_reference.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

// Parses the text of a path file (`name` is the file's name for messages). The format: GPX for a
// name ending .gpx, GeoJSON for .geojson (any case); otherwise by the first character: '<' GPX,
// '{' or '[' JSON, which is GeoJSON when its "type" is a GeoJSON type, else the path JSON;
// anything else CSV. Throws InputError("path", ...) naming the line or element (and a CSV's
// column): non-numbers, wrong column count, fewer than 2 points, more than 1,000,000; and for GPX
// or GeoJSON without `frame` (the scenario has no "geo"), that it needs one. `notes` (may be null)
// receives what was read but not used, such as a CSV's extra columns.
Waypoints parse_path_text(const std::string& text, const std::string& name,
                          std::vector<std::string>* notes = nullptr,
                          const GeoFrame* frame = nullptr);
// Reads a path file (at most 100 MB) and parses it with parse_path_text.
Waypoints read_path_file(const std::filesystem::path& file,
                         std::vector<std::string>* notes = nullptr,
                         const GeoFrame* frame = nullptr);

// A path whose z values are heights above the terrain (AGL) made absolute, with the terrain lookup
// of the cost model (Scenario::ground): z += ground(x, y). Without terrain, z stays.
void agl_to_absolute(const Scenario& scenario, Waypoints& path);

// Throws InputError("path", ...) unless the first point is the scenario's start and the last its
// target (within 1e-6 m per axis, scaled by the box size).
void require_endpoints(const Scenario& scenario, const Waypoints& path);

// Throws InputError("path", ...) when evaluating the path would visit more than
// kMaxPathCheckNodes (10 million) check nodes: a path of absurd length for its threat_step.
void require_check_node_budget(const Scenario& scenario, const Waypoints& path);

// The straight start-target line as `count` equally spaced waypoints.
Waypoints straight_path(const Scenario& scenario, std::size_t count);

}  // namespace sprout
