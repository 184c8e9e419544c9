// The built-in scenarios, kept as JSON text so that they read exactly like a user's file.
#include <stdexcept>

#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"

namespace sprout {
namespace {

// Tables 1 and 2 of the paper, over hills sprout generates itself (the paper's DEM is not
// published). The hills reach 250 m, below the 300 m start, so that the scenario is feasible; seed
// 17 puts a hill 27 m under the straight start-target line (the closest of seeds 1-25), so that a
// path that dips or swings around the threats meets the terrain.
constexpr const char* kPaperScenario = R"json({
  "name": "paper",
  "bounds": {"x": [0, 1045], "y": [0, 879], "z": [0, 400]},
  "start": [100, 100, 300],
  "target": [850, 750, 250],
  "uav": {"speed": 20, "safe_radius": 10, "max_yaw_deg": 45, "max_pitch_deg": 45},
  "altitude": {"min": 100, "max": 400, "cost_per_meter": 0.5, "reference": "absolute"},
  "maneuver": {"yaw_coeff": 0.6, "pitch_coeff": 0.4},
  "weights": {"length": 1, "altitude": 1, "threat": 1, "maneuver": 1},
  "evaluation": {"samples": 100, "threat_step": 1.0},
  "threats": [
    {"center": [400, 450, 300], "radius": 20},
    {"center": [480, 370, 300], "radius": 20},
    {"center": [560, 290, 300], "radius": 30},
    {"center": [300, 300, 300], "radius": 30}
  ],
  "terrain": {"type": "synthetic", "seed": 17, "cell_size": 5, "hills": 14, "max_height": 250}
})json";

}  // namespace

std::vector<std::string> builtin_scenario_names() {
  return {"paper"};
}

nlohmann::json builtin_scenario_document(const std::string& name) {
  if (name == "paper") return nlohmann::json::parse(kPaperScenario);
  throw InputError("scenario", "no built-in scenario named '" + name + "' (built-in: paper)");
}

}  // namespace sprout
