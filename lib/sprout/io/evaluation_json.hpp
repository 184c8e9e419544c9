#pragma once
// The evaluation report as JSON (the `eval` output; `plan` adds to it). Non-finite numbers are
// written as null, never as invalid JSON.
#include <nlohmann/json.hpp>

#include "sprout/objective/objective.hpp"

namespace sprout {

// {"feasible", "infeasible": [{reason, count, ...}], "cost": {"total", <term>: Z_i ...},
//  "weights": {<term>: b_i}, "safety": {...}}
nlohmann::json evaluation_to_json(const Evaluation& evaluation);

// A finite number as itself, anything else as null.
nlohmann::json finite_or_null(double x);

}  // namespace sprout
