#pragma once
// One path of the 3-D page as its script reads it (scene_html.hpp): waypoints, what hovering a
// waypoint shows and what the tube's colour says along the path.
#include <nlohmann/json.hpp>

#include <cstddef>

#include "sprout/figures/scene_html.hpp"

namespace sprout {

// value rounded to 1 / per_unit (per_unit 100: centimetres): the page shows no more, and the
// file is half the size of one with every digit.
double scene_round(double value, double per_unit);

// Throws InputError "scene.paths[index] (label): ..." for fewer than 2 waypoints or a waypoint
// that is not finite.
nlohmann::json scene_path_json(const Objective& objective, const ScenePath& path,
                               std::size_t index);

}  // namespace sprout
