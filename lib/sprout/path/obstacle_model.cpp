#include "sprout/path/obstacle_model.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout {

ObstacleModel::ObstacleModel(const Scenario& scenario, bool threat_sphere) : scenario_(&scenario) {
  radius_.reserve(scenario.zones.size());
  for (const auto& zone : scenario.zones) {
    radius_.push_back(threat_sphere ? zone.radii.hard : zone.obstacle_radius);
  }
}

// radius(o) is R_o or R_hard, within the index's extent: the threats it leaves out are clear.
bool ObstacleModel::in_threat(const Vec3& p) const {
  const auto& zones = scenario_->zones;
  thread_local std::vector<std::size_t> near;
  threats_near(*scenario_, p, p, 0.0, near, false);  // any one decides: order is free
  for (const std::size_t o : near) {
    double l = 0;
    if (zones[o].distance(p, l) && l <= radius_[o]) return true;
  }
  return false;
}

bool ObstacleModel::free_point(const Vec3& p) const {
  const Scenario& s = *scenario_;
  if (!s.bounds.contains(p)) return false;
  const double altitude = s.altitude_of(p);
  if (altitude < s.altitude.min || altitude > s.altitude.max) return false;
  if (s.terrain && p.z() - s.terrain->height(p.x(), p.y()) < s.uav.safe_radius) return false;
  return !in_threat(p);
}

bool ObstacleModel::segment_clear(const Vec3& a, const Vec3& b) const {
  if (!free_point(b)) return false;
  const Scenario& s = *scenario_;
  // The same check nodes as assess_safety (cost-model §3), so that a path this run accepts is
  // feasible under its own radius node by node.
  const SegmentNodes seg(a, b, s.evaluation.threat_step);
  thread_local std::vector<std::size_t> near;
  threats_near(s, a, b, 0.0, near, false);  // any one decides: order is free
  for (const std::size_t o : near) {
    const ThreatZone& zone = s.zones[o];
    if (segment_distance_lower_bound(zone, a, b) > radius_[o]) continue;
    for (std::size_t k = 0; k <= seg.m; ++k) {
      double l = 0;
      if (zone.distance(seg.node(k), l) && l <= radius_[o]) return false;
    }
  }
  if (s.terrain) {
    // A bilinear cell never rises above its corners: most growths fly clear of the block maxima.
    const double top = s.terrain->max_height_in(std::min(a.x(), b.x()), std::max(a.x(), b.x()),
                                                std::min(a.y(), b.y()), std::max(a.y(), b.y()));
    if (std::min(a.z(), b.z()) - top < s.uav.safe_radius) {
      for (std::size_t k = 0; k <= seg.m; ++k) {
        const Vec3 d = seg.node(k);
        if (d.z() - s.terrain->height(d.x(), d.y()) < s.uav.safe_radius) return false;
      }
    }
  }
  return true;
}

bool ObstacleModel::path_clear(const Waypoints& path) const {
  if (path.empty() || !free_point(path.front())) return false;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    if (!segment_clear(path[j], path[j + 1])) return false;
  }
  return true;
}

bool ObstacleModel::occludes_clipped(std::size_t o, const Vec3& a, const Vec3& b) const {
  const ThreatZone& zone = scenario_->zones[o];
  const double r = radius_[o];
  const Vec3 d = b - a;
  const double dz = b.z() - a.z();
  double t0 = 0, t1 = 1;
  if (dz == 0) {
    if (a.z() < zone.z_min || a.z() > zone.z_max) return false;
  } else {
    double lo = (zone.z_min - a.z()) / dz, hi = (zone.z_max - a.z()) / dz;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return segment_distance_lower_bound(zone, a + t0 * d, a + t1 * d) <= r;
}

bool ObstacleModel::occluded(const Vec3& a, const Vec3& b) const {
  thread_local std::vector<std::size_t> near;
  threats_near(*scenario_, a, b, 0.0, near, false);  // any one decides: order is free
  for (const std::size_t o : near) {
    if (occludes(o, a, b)) return true;
  }
  return false;
}

}  // namespace sprout
