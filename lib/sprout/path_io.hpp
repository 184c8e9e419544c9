#pragma once
// Reading a path a user hands to `sprout eval`: CSV `x,y,z` (an optional header line) or a result
// JSON with a "path" array of [x, y, z].
#include <filesystem>

#include "sprout/scenario.hpp"
#include "sprout/types.hpp"

namespace sprout {

// Throws InputError("path", ...) naming the line or element: unreadable file, non-numbers,
// wrong column count, fewer than 2 points, more than 1,000,000.
Waypoints read_path_file(const std::filesystem::path& file);

// Throws InputError("path", ...) unless the first point is the scenario's start and the last its
// target (within 1e-6 m per axis, scaled by the box size).
void require_endpoints(const Scenario& scenario, const Waypoints& path);

// The straight start-target line as `count` equally spaced waypoints.
Waypoints straight_path(const Scenario& scenario, std::size_t count);

}  // namespace sprout
