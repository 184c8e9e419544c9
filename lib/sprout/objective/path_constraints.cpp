#include "sprout/objective/path_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "sprout/base/constants.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/path/path_angles.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout {
namespace {

void put(double* g, std::size_t slot, const Vec3& v) {
  if (!g) return;
  g[3 * slot] += v.x();
  g[3 * slot + 1] += v.y();
  g[3 * slot + 2] += v.z();
}

// The distance from the continuous segment to the threat (a lower bound of every check node's l,
// so g <= 0 implies every node is clear). The closest point's parameter t* moves with the
// endpoints, but the distance is stationary in t there, so its gradient is (1-t*, t*) times the
// unit vector from the threat. A cylinder's z limits clip t; at a clipped end this is exact in
// value and only approximate in gradient.
double clearance_deficit(const ThreatZone& zone, double margin, const Vec3& a, const Vec3& b,
                         Vec3* ga, Vec3* gb) {
  const double required = zone.radii.hard + margin;
  Vec3 d = b - a, w = a - zone.center;
  double t_lo = 0, t_hi = 1;
  if (zone.shape == ThreatShape::cylinder) {
    if (d.z() != 0) {
      double t1 = (zone.z_min - a.z()) / d.z(), t2 = (zone.z_max - a.z()) / d.z();
      t_lo = std::max(t_lo, std::min(t1, t2));
      t_hi = std::min(t_hi, std::max(t1, t2));
    } else if (a.z() < zone.z_min || a.z() > zone.z_max) {
      t_hi = -1;
    }
    if (t_hi < t_lo) return -required;  // the segment passes above or below the cylinder
    d.z() = 0;
    w.z() = 0;
  }
  const double dd = d.squaredNorm();
  const double t = std::clamp(dd > 0 ? -w.dot(d) / dd : 0.0, t_lo, t_hi);
  const Vec3 q = w + t * d;
  const double dist = q.norm();
  if (ga && dist > 0) {
    const Vec3 u = q / dist;  // d(dist)/d(closest point); g = required - dist
    *ga = -(1 - t) * u;
    *gb = -t * u;
  }
  return required - dist;
}

}  // namespace

const char* to_string(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::threat_clearance:
      return "threat_clearance";
    case ConstraintKind::threat_group:
      return "threat_group";
    case ConstraintKind::terrain_clearance:
      return "terrain_clearance";
    case ConstraintKind::altitude_min:
      return "altitude_min";
    case ConstraintKind::altitude_max:
      return "altitude_max";
    case ConstraintKind::max_yaw:
      return "max_yaw";
    case ConstraintKind::max_pitch:
      return "max_pitch";
  }
  return "unknown";
}

PathConstraints::PathConstraints(const Scenario& s, std::size_t n, ConstraintOptions options)
    : scenario_(s), waypoints_(n), options_(std::move(options)) {
  if (n < 3) throw std::invalid_argument("PathConstraints: a path needs at least 3 waypoints");
  if (!options_.active_near.empty() && options_.active_near.size() != n) {
    throw std::invalid_argument("PathConstraints: active_near must have one point per waypoint");
  }
  const std::size_t segments = n - 1;
  std::vector<std::size_t> candidates;
  for (std::size_t j = 0; j < segments; ++j) {
    if (options_.active_near.empty()) {
      for (std::size_t o = 0; o < s.zones.size(); ++o) {
        info_.push_back({ConstraintKind::threat_clearance, j, o, j, 2});
      }
      continue;
    }
    // The index leaves out threats beyond threat_activation of their radii (threat_index.hpp).
    const auto& near = options_.active_near;
    threats_near(s, near[j], near[j + 1], options_.threat_activation, candidates);
    add_threat_rows(j, candidates);
  }
  // Rows whose starting value leaves more than bound_activation of slack are dropped, like the
  // far threat pairs: a local refinement does not move a path that far.
  const auto& near = options_.active_near;
  const bool reduce = !near.empty() && std::isfinite(options_.bound_activation);
  if (s.terrain) {
    for (std::size_t j = 0; j < segments; ++j) {
      if (reduce) {
        const double low = std::min(near[j].z(), near[j + 1].z());
        const double top = s.terrain->max_height_in(
            std::min(near[j].x(), near[j + 1].x()), std::max(near[j].x(), near[j + 1].x()),
            std::min(near[j].y(), near[j + 1].y()), std::max(near[j].y(), near[j + 1].y()));
        if (low - top - s.uav.safe_radius > options_.bound_activation) continue;
      }
      info_.push_back({ConstraintKind::terrain_clearance, j, 0, j, 2});
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double altitude = reduce ? s.altitude_of(near[i]) : 0;
    if (!reduce || altitude - s.altitude.min <= options_.bound_activation) {
      info_.push_back({ConstraintKind::altitude_min, i, 0, i, 1});
    }
    if (!reduce || s.altitude.max - altitude <= options_.bound_activation) {
      info_.push_back({ConstraintKind::altitude_max, i, 0, i, 1});
    }
  }
  if (options_.maneuver_limits) {
    for (std::size_t i = 1; i + 1 < n; ++i)
      info_.push_back({ConstraintKind::max_yaw, i, 0, i - 1, 3});
    for (std::size_t j = 0; j < segments; ++j) {
      info_.push_back({ConstraintKind::max_pitch, j, 0, j, 2});
    }
  }
  offsets_.assign(1, 0);
  for (const auto& c : info_) offsets_.push_back(offsets_.back() + 3 * c.waypoint_count);
}

// Segment j's rows for the threats within threat_activation of active_near's segment j: one per
// threat, in threat order, or, beyond threat_rows_per_segment of them, rows for the nearest and
// one group row for the rest.
void PathConstraints::add_threat_rows(std::size_t j, const std::vector<std::size_t>& candidates) {
  const auto& near = options_.active_near;
  thread_local std::vector<std::pair<double, std::size_t>> in_reach;  // (gap, threat)
  in_reach.clear();
  for (const std::size_t o : candidates) {
    const ThreatZone& zone = scenario_.zones[o];
    const double gap = segment_distance_lower_bound(zone, near[j], near[j + 1]) - zone.radii.hard;
    if (gap <= options_.threat_activation) in_reach.emplace_back(gap, o);
  }
  const std::size_t own = options_.threat_rows_per_segment;
  if (own == 0 || in_reach.size() <= own) {
    for (const auto& [gap, o] : in_reach) {
      info_.push_back({ConstraintKind::threat_clearance, j, o, j, 2});
    }
    return;
  }
  // The own-row threats: the `own` smallest gaps (ties to the lower index), then threat order.
  std::vector<std::pair<double, std::size_t>> nearest = in_reach;
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<long>(own - 1), nearest.end());
  const auto cut = nearest[own - 1];
  std::vector<std::size_t> grouped;
  for (const auto& pair : in_reach) {
    if (pair <= cut) {
      info_.push_back({ConstraintKind::threat_clearance, j, pair.second, j, 2});
    } else {
      grouped.push_back(pair.second);
    }
  }
  info_.push_back({ConstraintKind::threat_group, j, groups_.size(), j, 2});
  groups_.push_back(std::move(grouped));
}

void PathConstraints::evaluate(const Waypoints& path, double* values, double* jacobian) const {
  if (path.size() != waypoints_) {
    throw std::invalid_argument("PathConstraints::evaluate: wrong number of waypoints");
  }
  if (jacobian) std::fill(jacobian, jacobian + jacobian_size(), 0.0);
  for (std::size_t c = 0; c < info_.size(); ++c) {
    const ConstraintInfo& k = info_[c];
    double* g = jacobian ? jacobian + offsets_[c] : nullptr;
    switch (k.kind) {
      case ConstraintKind::threat_clearance:
        values[c] = threat_clearance(k, path, g);
        break;
      case ConstraintKind::threat_group:
        values[c] = threat_group(k, path, g);
        break;
      case ConstraintKind::terrain_clearance:
        values[c] = terrain_clearance(k, path, g);
        break;
      case ConstraintKind::altitude_min:
      case ConstraintKind::altitude_max:
        values[c] = altitude_bound(k, path, g);
        break;
      case ConstraintKind::max_yaw:
        values[c] = yaw_limit(k, path, g);
        break;
      case ConstraintKind::max_pitch:
        values[c] = pitch_limit(k, path, g);
        break;
    }
  }
}

double PathConstraints::threat_clearance(const ConstraintInfo& c, const Waypoints& p,
                                         double* g) const {
  Vec3 ga = Vec3::Zero(), gb = Vec3::Zero();
  const double value = clearance_deficit(scenario_.zones[c.threat], options_.margin, p[c.index],
                                         p[c.index + 1], g ? &ga : nullptr, g ? &gb : nullptr);
  put(g, 0, ga);
  put(g, 1, gb);
  return value;
}

// Log-sum-exp over the group's threats of their threat_clearance values: a smooth maximum that
// is never below the true one, with the gradient each threat's share of the sum weights.
double PathConstraints::threat_group(const ConstraintInfo& c, const Waypoints& p, double* g) const {
  const std::vector<std::size_t>& threats = groups_[c.threat];
  const double rho = options_.group_sharpness;
  thread_local std::vector<double> v;
  thread_local std::vector<Vec3> ga, gb;
  v.resize(threats.size());
  ga.assign(threats.size(), Vec3::Zero());
  gb.assign(threats.size(), Vec3::Zero());
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < threats.size(); ++k) {
    v[k] = clearance_deficit(scenario_.zones[threats[k]], options_.margin, p[c.index],
                             p[c.index + 1], g ? &ga[k] : nullptr, g ? &gb[k] : nullptr);
    top = std::max(top, v[k]);
  }
  double sum = 0;
  for (std::size_t k = 0; k < threats.size(); ++k) sum += std::exp(rho * (v[k] - top));
  if (g) {
    for (std::size_t k = 0; k < threats.size(); ++k) {
      const double share = std::exp(rho * (v[k] - top)) / sum;
      put(g, 0, share * ga[k]);
      put(g, 1, share * gb[k]);
    }
  }
  return top + std::log(sum) / rho;
}

// Log-sum-exp over the check nodes of v_k = terrain(x_k, y_k) + R_u + margin - z_k.
double PathConstraints::terrain_clearance(const ConstraintInfo& c, const Waypoints& p,
                                          double* g) const {
  const HeightField& ground = *scenario_.terrain;
  const SegmentNodes seg(p[c.index], p[c.index + 1], scenario_.evaluation.threat_step);
  const double offset = scenario_.uav.safe_radius + options_.margin;
  const double rho = options_.terrain_sharpness;
  thread_local std::vector<double> v, hx, hy;
  v.resize(seg.m + 1);
  hx.resize(seg.m + 1);
  hy.resize(seg.m + 1);
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k <= seg.m; ++k) {
    const Vec3 d = seg.node(k);
    v[k] = ground.height(d.x(), d.y(), hx[k], hy[k]) + offset - d.z();
    top = std::max(top, v[k]);
  }
  double sum = 0;
  for (std::size_t k = 0; k <= seg.m; ++k) sum += std::exp(rho * (v[k] - top));
  if (g) {
    for (std::size_t k = 0; k <= seg.m; ++k) {
      const double share = std::exp(rho * (v[k] - top)) / sum;
      const Vec3 dv(hx[k], hy[k], -1.0);
      const double t = seg.t(k);
      put(g, 0, share * (1 - t) * dv);
      put(g, 1, share * t * dv);
    }
  }
  return top + std::log(sum) / rho;
}

double PathConstraints::altitude_bound(const ConstraintInfo& c, const Waypoints& p,
                                       double* g) const {
  const Vec3& q = p[c.index];
  double hx = 0, hy = 0, alt = q.z();
  if (scenario_.altitude.reference == AltitudeReference::terrain && scenario_.terrain) {
    alt -= scenario_.terrain->height(q.x(), q.y(), hx, hy);
  }
  const Vec3 dalt(-hx, -hy, 1.0);
  if (c.kind == ConstraintKind::altitude_min) {
    put(g, 0, -dalt);
    return scenario_.altitude.min - alt;
  }
  put(g, 0, dalt);
  return alt - scenario_.altitude.max;
}

// The yaw of path_angles.hpp; 0 (and no gradient) for a leg under 1e-9 m.
double PathConstraints::yaw_limit(const ConstraintInfo& c, const Waypoints& p, double* g) const {
  const std::size_t j = c.index;
  const Vec2 k1(p[j].x() - p[j - 1].x(), p[j].y() - p[j - 1].y());
  const Vec2 k2(p[j + 1].x() - p[j].x(), p[j + 1].y() - p[j].y());
  double phi = 0;
  Vec2 g1, g2;
  if (yaw_between(k1, k2, phi, g ? &g1 : nullptr, g ? &g2 : nullptr) && g) {
    put(g, 0, Vec3(-g1.x(), -g1.y(), 0));
    put(g, 1, Vec3(g1.x() - g2.x(), g1.y() - g2.y(), 0));
    put(g, 2, Vec3(g2.x(), g2.y(), 0));
  }
  return phi - scenario_.uav.max_yaw_deg * kRadiansPerDegree;
}

double PathConstraints::pitch_limit(const ConstraintInfo& c, const Waypoints& p, double* g) const {
  Vec3 dtheta;
  const double theta = leg_pitch(p[c.index + 1] - p[c.index], g ? &dtheta : nullptr);
  if (g) {
    put(g, 0, -dtheta);
    put(g, 1, dtheta);
  }
  return theta - scenario_.uav.max_pitch_deg * kRadiansPerDegree;
}

}  // namespace sprout
