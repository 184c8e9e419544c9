#pragma once
// The 3-D page of a benchmark (`sprout bench --html`): each seeder's best path on one scenario.
#include <string>

#include "sprout/bench/bench_harness.hpp"
#include "sprout/figures/scene_html.hpp"

namespace sprout {

// One path per seeder (and per refined row) with a feasible run, labelled with its seed, the
// best first; seeders without one are left out. Every path is shown when the page opens.
SceneData bench_scene(const BenchResult& result, const Scenario& scenario);

}  // namespace sprout
