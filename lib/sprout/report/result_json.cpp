#include "sprout/report/result_json.hpp"

#include "sprout/io/evaluation_json.hpp"

namespace sprout {

nlohmann::json points_to_json(const Waypoints& points) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : points) a.push_back({p.x(), p.y(), p.z()});
  return a;
}

nlohmann::json seed_result_to_json(const SeedResult& r) {
  using nlohmann::json;
  json out;
  const Candidate* best = r.found()
                              ? &r.candidates.front()
                              : (r.best_infeasible.empty() ? nullptr : &r.best_infeasible.front());
  if (best) {
    out = evaluation_to_json(best->evaluation);
    out["path"] = points_to_json(best->path);
    out["control_points"] = points_to_json(best->control_points);
    out["route"] = best->route;
  } else {
    out["feasible"] = false;
    out["path"] = nullptr;
    out["control_points"] = nullptr;
    out["route"] = nullptr;
  }
  if (r.found()) {
    out["status"] = "feasible";
    out["message"] = "found " + std::to_string(r.candidates.size()) + " feasible candidate(s)";
  } else {
    out["status"] = "no feasible path";
    out["message"] =
        best ? "no feasible path in " + std::to_string(r.iterations) +
                   " iteration(s); the least infeasible one is reported: " +
                   first_infeasibility(best->evaluation)
             : "no path reached the target in " + std::to_string(r.iterations) + " iteration(s)";
  }
  json history = json::array();
  for (double z : r.history) history.push_back(finite_or_null(z));
  out["history"] = history;
  out["iterations_to_best"] = r.found() ? json(r.candidates.front().iteration) : json(nullptr);
  out["iterations"] = r.iterations;
  out["evaluations"] = r.evaluations;
  out["stop_reason"] = r.stop_reason;
  out["infeasible_offers"] = r.infeasible_offers;
  json candidates = json::array();
  for (const auto& c : r.candidates) {
    candidates.push_back({{"total", finite_or_null(c.evaluation.total)},
                          {"length", c.evaluation.term("length")},
                          {"route", c.route},
                          {"control_points", c.control_points.size()},
                          {"iteration", c.iteration}});
  }
  out["candidates"] = candidates;
  return out;
}

}  // namespace sprout
