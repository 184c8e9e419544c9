#pragma once
// The 3-D view of a plan (`--html FILE` on plan, eval and bench): one self-contained HTML page
// with the terrain, the altitude band, the threats, the endpoints and the paths, drawn by three.js
// in the browser. Everything is inlined (three.js, the page's script, the scene data as JSON), so
// the page opens from file:// without a network or a server (docs/cli.md, "--html").
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "sprout/objective/objective.hpp"

namespace sprout {

struct ScenePath {
  std::string label;    // shown in the legend and the switch list
  std::string role;     // "path" (the result), "candidate", "seed" or "seeder" (bench)
  Waypoints points;     // at least 2, every coordinate finite
  bool visible = true;  // shown when the page opens; the reader can switch it
};

struct SceneData {
  std::string title;
  // The first path is the one the title's Z and its terms are of; it is drawn on top.
  std::vector<ScenePath> paths;
};

// The terrain is drawn from at most this many grid nodes: a DEM is decimated to every k-th node
// in both directions (k the smallest that fits), and the page says so.
constexpr std::size_t kSceneTerrainNodes = 40000;

// The scene as the page's script reads it: scenario geometry, the decimated terrain, each
// path's waypoints with what hovering shows (height above terrain, threat clearance, turn and
// pitch) and its cost along its length (threat level 0..1, segments breaking the turn or pitch
// limit), each path's exact Z and terms. Throws InputError naming the field ("scene.paths[1]
// (seed): waypoint 7 ...") for a path with a non-finite coordinate or fewer than 2 waypoints,
// or a scenario whose DEM is not loaded. No path at all is fine: the page shows the scene.
nlohmann::json scene_json(const Objective& objective, const SceneData& data);

// The whole page: scene_json() and the embedded scripts inside one HTML document.
std::string scene_html(const Objective& objective, const SceneData& data);

}  // namespace sprout
