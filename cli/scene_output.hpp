#pragma once
// `--html FILE` of plan, eval and bench: the 3-D page of the scene (figures/scene_html.hpp).
#include <string>

#include "output.hpp"
#include "sprout/figures/scene_html.hpp"

namespace sprout::cli {

// The page as a file to write with the others. A path the page cannot draw (a non-finite
// waypoint) is refused as "--html: ...", before any file is written.
OutputFile scene_output(const std::string& file, const Objective& objective, const SceneData& data);

}  // namespace sprout::cli
