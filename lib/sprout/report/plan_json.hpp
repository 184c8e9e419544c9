#pragma once
// The result of a planning run as JSON: the file `sprout plan --out` writes and the Python
// module returns. Everything that depends on the clock is in one "timing_ms" object, so that two
// runs with the same scenario, seed and options give byte-identical JSON once it is removed.
#include <nlohmann/json.hpp>

#include <string>

#include "sprout/pipeline/planner.hpp"

namespace sprout {

// What the run was asked to do, echoed in the result.
struct PlanLabels {
  std::string scenario, seeder, refiner = "none";
  std::uint64_t seed = 0;
  nlohmann::json seeder_options = nlohmann::json::object();
  nlohmann::json refiner_options = nlohmann::json::object();
};

// seed_result_to_json of the final candidates, plus "scenario", "seeder", "seed", "options",
// "refiner", "refine_options", "stages" (seed, then refine, each with "method", "status",
// "message", "cost", "evaluations"; refine also has one report per candidate), "seed_path" (the
// best seed before refinement) and "timing_ms": {"total", "seed", "refine", "refine_candidates"}.
nlohmann::json plan_result_to_json(const PlanResult& result, const PlanLabels& labels);

}  // namespace sprout
