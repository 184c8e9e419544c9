#pragma once
// The result of a seeding run as JSON: the `eval` fields of the best path, the path itself, its
// control points, and how the search went (the file `sprout plan --out` writes).
#include <nlohmann/json.hpp>

#include "sprout/pipeline/seeder.hpp"

namespace sprout {

// {"status": "feasible" | "no feasible path", "message", <evaluation_to_json of the best path>,
//  "path", "control_points", "history", "iterations_to_best", "iterations", "evaluations",
//  "stop_reason", "infeasible_offers", "candidates": [...]}. No timings: see plan_json.hpp. Without
//  any path at all, "path" is null and "message" says why.
nlohmann::json seed_result_to_json(const SeedResult& result);

nlohmann::json points_to_json(const Waypoints& points);

}  // namespace sprout
