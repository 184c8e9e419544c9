#include "sprout/report/plan_report.hpp"

#include <cstdio>
#include <cstring>

namespace sprout {

nlohmann::json weights_to_json(const Objective& objective) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& t : objective.terms()) j[t.term->name()] = t.weight;
  return j;
}

PlanLabels plan_labels(const PlanSetup& setup, const PlanAssembly& assembly,
                       const std::string& scenario) {
  return {scenario,
          setup.seeder,
          assembly.refiner_method,
          setup.seed,
          assembly.seeder_options.to_json(),
          assembly.refiner_options.to_json()};
}

nlohmann::json plan_report_json(const PlanResult& result, const PlanLabels& labels,
                                const Objective& objective) {
  nlohmann::json report = plan_result_to_json(result, labels);
  report["weights"] = weights_to_json(objective);
  // The terms whose gradient refinement estimated by central differences (finite_difference.hpp).
  const std::vector<std::string> estimated = terms_without_gradient(objective);
  if (!estimated.empty()) report["finite_difference_gradients"] = estimated;
  return report;
}

std::string plan_method(const PlanLabels& labels) {
  return labels.refiner == "none" ? labels.seeder : labels.seeder + " + " + labels.refiner;
}

std::string weighted_terms_text(const Evaluation& e) {
  std::string text;
  for (const auto& t : e.terms) {
    if (t.weight == 0) continue;  // it adds nothing to Z
    char item[160];
    if (t.name == "length") {
      std::snprintf(item, sizeof item, "length %.1f m", t.value);
    } else if (t.name == "altitude" || t.name == "threat") {
      std::snprintf(item, sizeof item, "%s %.2f", t.name.c_str(), t.value);
    } else if (t.name == "maneuver") {
      std::snprintf(item, sizeof item, "maneuver %.3f", t.value);
    } else {
      std::snprintf(item, sizeof item, "%.60s %.6g", t.name.c_str(), t.value);
    }
    text += (text.empty() ? "" : ", ") + std::string(item);
    if (t.weight != 1) {
      std::snprintf(item, sizeof item, " at weight %g", t.weight);
      text += item;
    }
  }
  return text.empty() ? "every weight 0" : text;
}

std::string plan_summary_text(const PlanResult& r, const PlanLabels& labels) {
  char line[1024];
  const std::string method = plan_method(labels);
  const auto seed = static_cast<unsigned long long>(labels.seed);
  if (r.found()) {
    const Candidate& best = r.candidates.front();
    const Evaluation& e = best.evaluation;
    char origin[200];
    if (r.straight_line_reported) {
      std::snprintf(origin, sizeof origin,
                    "the seeder found no path: the straight start-target line is the seed%s",
                    r.refinement ? ", refined" : "");
    } else if (!r.refinement) {
      std::snprintf(origin, sizeof origin, "found at iteration %zu of %zu", best.iteration,
                    r.seeding.iterations);
    } else {
      std::snprintf(origin, sizeof origin,
                    "best seed Z %.2f; refined from the candidate of iteration %zu of %zu",
                    r.seeding.candidates.front().evaluation.total, best.iteration,
                    r.seeding.iterations);
      // The polish moves the refined path itself: without it the line would credit the
      // refiner with Z it did not reach.
      if (r.polish && r.polish->skipped.empty() && r.polish->moves > 0) {
        const std::size_t used = std::strlen(origin);
        std::snprintf(origin + used, sizeof origin - used, "; polished from Z %.2f (%zu move(s))",
                      r.polish->before, r.polish->moves);
      }
    }
    // The route names every threat: on a long list the result JSON holds it.
    const std::string route = best.route.empty()        ? "(no threats)"
                              : best.route.size() <= 16 ? best.route
                                                        : "in the result JSON";
    std::snprintf(line, sizeof line,
                  "%s on '%s' (seed %llu): feasible, Z = %.2f (%s); route %s; %s; %zu "
                  "candidate(s); %.3f s\n",
                  method.c_str(), labels.scenario.c_str(), seed, e.total,
                  weighted_terms_text(e).c_str(), route.c_str(), origin, r.candidates.size(),
                  r.seconds);
  } else {
    std::snprintf(line, sizeof line, "%s on '%s' (seed %llu): %s; %.3f s\n", method.c_str(),
                  labels.scenario.c_str(), seed, r.failure_reason().c_str(), r.seconds);
  }
  std::string text = line;
  if (r.interrupted) text += "interrupted: the best path so far is the result\n";
  if (r.refine_stage.status != "ok") {
    text += "refinement " + r.refine_stage.status + ": " + r.refine_stage.message + "\n";
  }
  return text;
}

}  // namespace sprout
