#include "sprout/bench/bench_scene.hpp"

#include <algorithm>

namespace sprout {

SceneData bench_scene(const BenchResult& r, const Scenario& scenario) {
  std::vector<const BenchRun*> best;
  for (const auto& s : r.summaries) {
    if (s.scenario == scenario.name && s.feasible_runs > 0) best.push_back(&r.runs[s.best_run]);
  }
  std::stable_sort(best.begin(), best.end(), [](const BenchRun* a, const BenchRun* b) {
    return a->best.total < b->best.total;
  });
  SceneData data;
  data.title = "sprout bench: " + scenario.name + ", the best path of each seeder";
  for (const BenchRun* run : best) {
    // The page adds each path's Z and route to its label.
    const std::string label = run->seeder + " (seed " + std::to_string(run->seed) + ")";
    data.paths.push_back({label, "seeder", run->best_path, true});
  }
  return data;
}

}  // namespace sprout
