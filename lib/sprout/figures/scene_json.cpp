// The scene data of the 3-D page: the scenario's geometry and the decimated terrain. The paths
// are scene_paths.cpp's.
#include <algorithm>
#include <cmath>

#include "sprout/base/input_error.hpp"
#include "sprout/figures/scene_html.hpp"
#include "sprout/figures/scene_paths.hpp"

namespace sprout {
namespace {

using json = nlohmann::json;

json scene_vec3(const Vec3& p) {
  return json::array({scene_round(p.x(), 100), scene_round(p.y(), 100), scene_round(p.z(), 100)});
}

// Every k-th node of the height field in both directions, the last row and column always kept,
// so that the mesh spans the whole grid. Heights to a decimetre: what a screen can show.
json terrain_json(const HeightField& h) {
  const std::size_t nodes = h.rows() * h.cols();
  std::size_t k = 1;
  while ((h.rows() + k - 1) / k * ((h.cols() + k - 1) / k) > kSceneTerrainNodes) ++k;
  auto picks = [k](std::size_t n) {
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < n; i += k) at.push_back(i);
    if (at.back() != n - 1) at.push_back(n - 1);
    return at;
  };
  const std::vector<std::size_t> rows = picks(h.rows()), cols = picks(h.cols());
  json xs = json::array(), ys = json::array(), heights = json::array();
  for (std::size_t c : cols) {
    xs.push_back(scene_round(h.origin_x() + h.cell_size() * static_cast<double>(c), 100));
  }
  for (std::size_t r : rows) {
    ys.push_back(scene_round(h.origin_y() + h.cell_size() * static_cast<double>(r), 100));
  }
  for (std::size_t r : rows) {
    for (std::size_t c : cols) heights.push_back(scene_round(h.at(r, c), 10));
  }
  return {{"xs", std::move(xs)},
          {"ys", std::move(ys)},
          {"heights", std::move(heights)},
          {"source_rows", h.rows()},
          {"source_cols", h.cols()},
          {"source_nodes", nodes},
          {"stride", k},
          {"min", h.min_height()},
          {"max", h.max_height()}};
}

// A cylinder that is open above or below is drawn to the edge of what is shown: the box, or the
// terrain when it reaches further.
json threat_json(const ThreatZone& z, double low, double high) {
  json t = {{"shape", z.shape == ThreatShape::sphere ? "sphere" : "cylinder"},
            {"obstacle", z.obstacle_radius},
            {"hard", z.radii.hard},
            {"danger", z.radii.danger}};
  if (z.shape == ThreatShape::sphere) {
    t["center"] = scene_vec3(z.center);
  } else {
    t["center"] = json::array({z.center.x(), z.center.y()});
    t["z"] = json::array(
        {std::isfinite(z.z_min) ? z.z_min : low, std::isfinite(z.z_max) ? z.z_max : high});
  }
  return t;
}

void require_terrain_loaded(const Scenario& s) {
  if (s.terrain_spec.kind == TerrainKind::none || s.terrain) return;
  throw InputError("scene.terrain",
                   s.terrain_spec.kind == TerrainKind::dem
                       ? "the scenario's DEM '" + s.terrain_spec.dem.file + "' is not loaded"
                       : "the scenario's synthetic terrain is not generated");
}

}  // namespace

double scene_round(double value, double per_unit) {
  return std::round(value * per_unit) / per_unit;
}

json scene_json(const Objective& objective, const SceneData& data) {
  const Scenario& s = objective.scenario();
  require_terrain_loaded(s);
  const double low = std::min(s.bounds.min.z(), s.terrain ? s.terrain->min_height() : 0.0);
  const double high = std::max(s.bounds.max.z(), s.terrain ? s.terrain->max_height() : 0.0);
  json threats = json::array();
  for (const auto& z : s.zones) threats.push_back(threat_json(z, low, high));
  json paths = json::array();
  for (std::size_t i = 0; i < data.paths.size(); ++i) {
    paths.push_back(scene_path_json(objective, data.paths[i], i));
  }
  const char* reference =
      s.altitude.reference == AltitudeReference::terrain ? "terrain" : "absolute";
  return {
      {"title", data.title},
      {"scenario", s.name},
      {"bounds", {{"min", scene_vec3(s.bounds.min)}, {"max", scene_vec3(s.bounds.max)}}},
      {"start", scene_vec3(s.start)},
      {"target", scene_vec3(s.target)},
      {"altitude", {{"min", s.altitude.min}, {"max", s.altitude.max}, {"reference", reference}}},
      {"limits", {{"yaw_deg", s.uav.max_yaw_deg}, {"pitch_deg", s.uav.max_pitch_deg}}},
      {"terrain", s.terrain ? terrain_json(*s.terrain) : json(nullptr)},
      {"threats", std::move(threats)},
      {"paths", std::move(paths)}};
}

}  // namespace sprout
