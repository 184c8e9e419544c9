#include "sprout/figures/scene_plan.hpp"

namespace sprout {

SceneData plan_scene(const PlanResult& r, const std::string& title, const std::string& method) {
  SceneData data;
  data.title = title;
  if (r.found()) {
    data.paths.push_back({method, "path", r.candidates.front().path, true});
  } else if (!r.seeding.best_infeasible.empty()) {
    data.paths.push_back({"least infeasible path (no feasible path)", "path",
                          r.seeding.best_infeasible.front().path, true});
  }
  // The seeder's best before refinement: what the refiner started from (as --svg draws it).
  if (r.refinement && r.seeding.found()) {
    data.paths.push_back(
        {"seed (before refinement)", "seed", r.seeding.candidates.front().path, true});
  }
  for (std::size_t i = 1; i < r.candidates.size(); ++i) {
    const std::string& route = r.candidates[i].route;
    data.paths.push_back(
        {"candidate " + std::to_string(i + 1) + (route.empty() ? "" : " (route " + route + ")"),
         "candidate", r.candidates[i].path, false});
  }
  return data;
}

}  // namespace sprout
