#include "sprout/report/plan_json.hpp"

#include <algorithm>
#include <limits>

#include "sprout/io/evaluation_json.hpp"
#include "sprout/report/result_json.hpp"

namespace sprout {
namespace {

using nlohmann::json;

double best_cost(const std::vector<Candidate>& candidates) {
  return candidates.empty() ? std::numeric_limits<double>::infinity()
                            : candidates.front().evaluation.total;
}

// The lowest exact Z of candidates in any order (+inf when none is feasible).
double cheapest(const std::vector<Candidate>& candidates) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) best = std::min(best, c.evaluation.total);
  return best;
}

json stage_json(const char* stage, const std::string& method, const StageOutcome& outcome,
                double cost, std::size_t evaluations) {
  return {{"stage", stage},
          {"method", method},
          {"status", outcome.status},
          {"message", outcome.message},
          {"cost", finite_or_null(cost)},
          {"evaluations", evaluations}};
}

json refine_reports(const RefineResult& refined, std::size_t& evaluations) {
  json reports = json::array();
  for (const auto& r : refined.reports) {
    evaluations += r.evaluations;
    reports.push_back({{"before", finite_or_null(r.before)},
                       {"after", finite_or_null(r.after)},
                       {"accepted", r.accepted},
                       {"route_before", r.route_before},
                       {"route_after", r.route_after},
                       {"status", r.status},
                       {"message", r.message},
                       {"iterations", r.iterations},
                       {"evaluations", r.evaluations}});
  }
  return reports;
}

}  // namespace

json plan_result_to_json(const PlanResult& result, const PlanLabels& labels) {
  SeedResult final_result = result.seeding;
  final_result.candidates = result.candidates;
  json out = seed_result_to_json(final_result);
  if (!result.found()) out["message"] = result.failure_reason();
  // A stop request (Ctrl-C, SIGTERM, KeyboardInterrupt) ended the plan early: the path is the
  // best so far, not what the budget would have given.
  out["interrupted"] = result.interrupted;
  out["scenario"] = labels.scenario;
  out["seeder"] = labels.seeder;
  out["seed"] = labels.seed;
  out["options"] = labels.seeder_options;
  // Options left at 0 ("derived from the scenario") show the value the seeder derived, and are
  // named in derived_options: so that "options" is what the run used, and can be set again.
  if (!result.seeding.derived_options.empty()) {
    json derived = json::array();
    for (const auto& [name, value] : result.seeding.derived_options) {
      out["options"][name] = value;
      derived.push_back(name);
    }
    out["derived_options"] = derived;
  }
  out["refiner"] = labels.refiner;
  if (labels.refiner != "none") out["refine_options"] = labels.refiner_options;

  json timing = {{"total", result.seconds * 1000.0}, {"seed", result.seed_stage.seconds * 1000.0}};
  json stages = json::array();
  stages.push_back(stage_json("seed", labels.seeder, result.seed_stage,
                              best_cost(result.seeding.candidates), result.seeding.evaluations));
  if (labels.refiner != "none") {
    std::size_t evaluations = 0;
    json reports = json::array();
    json refine_times = json::array();
    if (result.refinement) {
      reports = refine_reports(*result.refinement, evaluations);
      for (const auto& r : result.refinement->reports) refine_times.push_back(r.seconds * 1000.0);
    }
    const bool polished = result.polish && result.polish->moves > 0;
    // The refiner's own best: before the polish, when it improved the path.
    const double refined = polished            ? result.polish->before
                           : result.refinement ? best_cost(result.candidates)
                                               : std::numeric_limits<double>::infinity();
    json stage = stage_json("refine", labels.refiner, result.refine_stage, refined, evaluations);
    stage["candidates"] = reports;
    if (result.shortcut || result.shortcut_stage.status != "ok") {
      // The control-point shortcut the refiner started from (control_shortcut.hpp).
      stage["shortcut"] = {
          {"status", result.shortcut_stage.status},
          {"message", result.shortcut_stage.message},
          {"cost", finite_or_null(result.shortcut ? cheapest(result.shortcut->candidates)
                                                  : std::numeric_limits<double>::infinity())},
          {"evaluations", result.shortcut ? result.shortcut->evaluations : 0},
          {"shortcuts", result.shortcut ? result.shortcut->shortcuts : 0}};
      timing["shortcut"] = result.shortcut_stage.seconds * 1000.0;
    }
    if (result.polish || result.polish_stage.status != "ok") {
      // The waypoint polish of the best refined path on the exact cost (waypoint_polish.hpp).
      stage["polish"] = {
          {"status", result.polish_stage.status},
          {"message", result.polish_stage.message},
          {"before", finite_or_null(result.polish ? result.polish->before
                                                  : std::numeric_limits<double>::infinity())},
          {"cost", finite_or_null(result.polish ? result.polish->candidate.evaluation.total
                                                : std::numeric_limits<double>::infinity())},
          {"evaluations", result.polish ? result.polish->evaluations : 0},
          {"moves", result.polish ? result.polish->moves : 0}};
      timing["polish"] = result.polish_stage.seconds * 1000.0;
    }
    stages.push_back(stage);
    timing["refine"] = result.refine_stage.seconds * 1000.0;
    timing["refine_candidates"] = refine_times;
  }
  out["stages"] = stages;
  out["seed_route"] =
      result.seeding.found() ? json(result.seeding.candidates.front().route) : json(nullptr);
  out["seed_path"] = result.seeding.found() ? points_to_json(result.seeding.candidates.front().path)
                                            : json(nullptr);
  out["timing_ms"] = timing;
  return out;
}

}  // namespace sprout
