#pragma once
// What the 3-D page of a planning run shows (`sprout plan --html`, sprout.plan(html=...)): the
// same choice for every front end.
#include <string>

#include "sprout/figures/scene_html.hpp"
#include "sprout/pipeline/planner.hpp"

namespace sprout {

// The best path (or, when none is feasible, the least infeasible one seen), the seed it was
// refined from, and every other refined candidate with its route (hidden until switched on).
// `method` names the best path ("mspgpp + nlopt").
SceneData plan_scene(const PlanResult& result, const std::string& title, const std::string& method);

}  // namespace sprout
