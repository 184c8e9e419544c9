#include "sprout/io/evaluation_json.hpp"

#include <cmath>

namespace sprout {

nlohmann::json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json evaluation_to_json(const Evaluation& e) {
  using nlohmann::json;
  json out;
  out["feasible"] = e.feasible;
  json reasons = json::array();
  for (const auto& v : e.safety.violations) {
    json r = {{"reason", to_string(v.kind)},
              {"count", v.count},
              {"first", {v.where.x(), v.where.y(), v.where.z()}},
              {"worst_m", finite_or_null(v.worst)},
              {"message", v.message}};
    if (v.threat) r["threat"] = *v.threat;
    if (v.kind == ViolationKind::outside_bounds || v.kind == ViolationKind::altitude_band) {
      r["waypoint"] = v.segment_or_waypoint;
    } else {
      r["segment"] = v.segment_or_waypoint;
    }
    reasons.push_back(r);
  }
  for (const auto& t : e.infinite_terms) {
    reasons.push_back({{"reason", "cost_term"},
                       {"term", t.term},
                       {"message", "cost term '" + t.term + "': " + t.reason}});
  }
  if (!e.fault.empty()) reasons.push_back({{"reason", "cost_fault"}, {"message", e.fault}});
  out["infeasible"] = reasons;
  json cost = {{"total", finite_or_null(e.total)}};
  json weights = json::object();
  for (const auto& t : e.terms) {
    cost[t.name] = finite_or_null(t.value);
    weights[t.name] = t.weight;
  }
  out["cost"] = cost;
  out["weights"] = weights;
  const auto& s = e.safety;
  out["safety"] = {{"min_threat_clearance", finite_or_null(s.min_threat_clearance)},
                   {"min_terrain_clearance", finite_or_null(s.min_terrain_clearance)},
                   {"max_yaw_deg", finite_or_null(s.max_yaw_deg)},
                   {"max_pitch_deg", finite_or_null(s.max_pitch_deg)},
                   {"within_maneuver_limits", s.within_maneuver_limits}};
  return out;
}

}  // namespace sprout
