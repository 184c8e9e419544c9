#pragma once
// The report of a plan as every front end gives it: the result JSON with the objective's
// weights, and the one-line summary the command line prints on stderr. Front ends only print
// or convert these.
#include <nlohmann/json.hpp>

#include <string>

#include "sprout/objective/objective.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/report/plan_json.hpp"

namespace sprout {

// {"length": b1, ...}: the weights an objective uses, in its order.
nlohmann::json weights_to_json(const Objective& objective);

// What a set-up asked for, as the result echoes it.
PlanLabels plan_labels(const PlanSetup& setup, const PlanAssembly& assembly,
                       const std::string& scenario);

// plan_result_to_json plus "weights".
nlohmann::json plan_report_json(const PlanResult& result, const PlanLabels& labels,
                                const Objective& objective);

// Every term of non-zero weight with its unweighted value, in the objective's order, and its
// weight when not 1: "length 1021.3 m, altitude 10.52, threat 0.00, maneuver 1.163".
std::string weighted_terms_text(const Evaluation& evaluation);

// "mspgpp + nlopt:LD_SLSQP on 'paper' (seed 1): feasible, Z = ..." or why no path was found,
// each line ending in '\n'; a second line when refinement did not end "ok".
std::string plan_summary_text(const PlanResult& result, const PlanLabels& labels);

// The method's name in summaries and figures: "mspgpp" or "mspgpp + nlopt:LD_SLSQP".
std::string plan_method(const PlanLabels& labels);

}  // namespace sprout
