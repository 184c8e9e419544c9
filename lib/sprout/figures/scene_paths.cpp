// A path of the 3-D page: its waypoints, what hovering one shows, and what the tube's colour
// says along the path. Computed here, by the cost model's own functions, so that the page shows
// what sprout scores rather than a JavaScript re-implementation of it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sprout/base/input_error.hpp"
#include "sprout/figures/scene_paths.hpp"
#include "sprout/path/path_angles.hpp"
#include "sprout/path/route.hpp"

namespace sprout {
namespace {

using json = nlohmann::json;
constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr double kLimitTolerance = 1e-9;  // degrees, as the feasibility check reads a limit

void require_drawable(const ScenePath& path, std::size_t index) {
  const std::string field = "scene.paths[" + std::to_string(index) + "] (" + path.label + ")";
  if (path.points.size() < 2) {
    throw InputError(field,
                     "needs at least 2 waypoints, got " + std::to_string(path.points.size()));
  }
  for (std::size_t j = 0; j < path.points.size(); ++j) {
    if (!path.points[j].allFinite()) {
      throw InputError(field, "waypoint " + std::to_string(j) + " is not finite");
    }
  }
}

// Clearance to the nearest threat's hard radius (l - R_hard; negative inside) and the threat
// level: 0 outside every danger radius, rising linearly to 1 at the hard radius.
void threat_figures(const Scenario& s, const Vec3& p, double& clearance, double& level) {
  clearance = std::numeric_limits<double>::infinity();
  level = 0;
  for (const auto& zone : s.zones) {
    double l = 0;
    if (!zone.distance(p, l)) continue;
    const double hard = zone.radii.hard, danger = zone.radii.danger;
    clearance = std::min(clearance, l - hard);
    if (l >= danger) continue;
    level =
        std::max(level, danger > hard ? std::clamp((danger - l) / (danger - hard), 0.0, 1.0) : 1.0);
  }
}

json rounded_or_null(double v, double per_unit) {
  return std::isfinite(v) ? json(scene_round(v, per_unit)) : json(nullptr);
}

json scene_evaluation(const Evaluation& e) {
  json terms = json::array();
  for (const auto& t : e.terms) {
    terms.push_back(
        {{"name", t.name}, {"weight", t.weight}, {"value", rounded_or_null(t.value, 1e3)}});
  }
  json out = {{"z", rounded_or_null(e.total, 1e3)},
              {"feasible", e.feasible},
              {"terms", std::move(terms)},
              {"max_yaw_deg", scene_round(e.safety.max_yaw_deg, 100)},
              {"max_pitch_deg", scene_round(e.safety.max_pitch_deg, 100)}};
  if (!e.fault.empty()) out["fault"] = e.fault;
  if (!e.safety.violations.empty()) out["violation"] = e.safety.violations.front().message;
  return out;
}

}  // namespace

json scene_path_json(const Objective& objective, const ScenePath& path, std::size_t index) {
  require_drawable(path, index);
  const Scenario& s = objective.scenario();
  const Waypoints& p = path.points;
  const std::size_t n = p.size();
  json points = json::array(), agl = json::array(), clearance = json::array(),
       level = json::array(), yaw = json::array(), pitch = json::array(), bad = json::array();
  std::vector<double> yaw_deg(n, 0.0), pitch_deg(n - 1);
  for (std::size_t j = 1; j + 1 < n; ++j) yaw_deg[j] = yaw_angle(p, j) * kDegrees;
  for (std::size_t j = 0; j + 1 < n; ++j) pitch_deg[j] = pitch_angle(p, j) * kDegrees;
  for (std::size_t j = 0; j < n; ++j) {
    points.push_back(json::array(
        {scene_round(p[j].x(), 100), scene_round(p[j].y(), 100), scene_round(p[j].z(), 100)}));
    agl.push_back(scene_round(p[j].z() - s.ground(p[j].x(), p[j].y()), 100));
    double c = 0, t = 0;
    threat_figures(s, p[j], c, t);
    clearance.push_back(rounded_or_null(c, 100));
    level.push_back(scene_round(t, 1000));
    yaw.push_back(scene_round(yaw_deg[j], 100));
    // The pitch of the leg out of the waypoint; the target's is the leg into it.
    pitch.push_back(scene_round(pitch_deg[std::min(j, n - 2)], 100));
  }
  const double yaw_limit = s.uav.max_yaw_deg + kLimitTolerance;
  const double pitch_limit = s.uav.max_pitch_deg + kLimitTolerance;
  std::size_t broken = 0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const bool breaks =
        pitch_deg[j] > pitch_limit || yaw_deg[j] > yaw_limit || yaw_deg[j + 1] > yaw_limit;
    bad.push_back(breaks ? 1 : 0);
    broken += breaks ? 1 : 0;
  }
  return {{"label", path.label},
          {"role", path.role},
          {"visible", path.visible},
          {"route", route_of(s, p)},
          {"evaluation", scene_evaluation(objective.evaluate(p))},
          {"points", std::move(points)},
          {"agl", std::move(agl)},
          {"clearance", std::move(clearance)},
          {"threat", std::move(level)},
          {"yaw", std::move(yaw)},
          {"pitch", std::move(pitch)},
          {"bad", std::move(bad)},
          {"broken_segments", broken}};
}

}  // namespace sprout
