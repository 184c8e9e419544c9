#include "sprout/objective/feasibility_penalty.hpp"

#include <algorithm>

#include "sprout/objective/node_scan.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/threats_near_kept.hpp"

namespace sprout {
namespace {

// Squared excursion of waypoints outside the box and the altitude band (eq. 4).
double waypoint_penalty(const Scenario& s, const Waypoints& path, Waypoints* grad) {
  double total = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Vec3& p = path[i];
    for (int a = 0; a < 3; ++a) {
      const double below = s.bounds.min[a] - p[a], above = p[a] - s.bounds.max[a];
      if (below > 0) {
        total += below * below;
        if (grad) (*grad)[i][a] -= 2 * below;
      } else if (above > 0) {
        total += above * above;
        if (grad) (*grad)[i][a] += 2 * above;
      }
    }
    double dh_dx = 0, dh_dy = 0;
    double alt = p.z();
    if (s.altitude.reference == AltitudeReference::terrain && s.terrain) {
      alt -= s.terrain->height(p.x(), p.y(), dh_dx, dh_dy);
    }
    // d(alt)/dp = (-dh/dx, -dh/dy, 1)
    const Vec3 dalt(-dh_dx, -dh_dy, 1.0);
    const double low = s.altitude.min - alt, high = alt - s.altitude.max;
    if (low > 0) {
      total += low * low;
      if (grad) (*grad)[i] -= 2 * low * dalt;
    } else if (high > 0) {
      total += high * high;
      if (grad) (*grad)[i] += 2 * high * dalt;
    }
  }
  return total;
}

// Accumulates the penalty of one segment's check nodes: sum of w_k depth_k^2 with w_k = c_k s/m.
// The gradient has two parts: the nodes' positions, and the segment length inside w_k.
class SegmentPenalty {
 public:
  explicit SegmentPenalty(const SegmentNodes& seg) : seg_(seg) {}
  void add(std::size_t k, double depth, const Vec3& ddepth, bool with_gradient) {
    const double c = (k == 0 || k == seg_.m) ? 0.5 : 1.0;
    sum_ += c * depth * depth;
    if (!with_gradient) return;
    const Vec3 g = (2 * c * seg_.spacing * depth) * ddepth;
    const double t = seg_.t(k);
    g_a_ += (1 - t) * g;
    g_b_ += t * g;
  }
  double finish(std::size_t j, Waypoints* grad) const {
    if (grad) {
      Vec3 g_a = g_a_, g_b = g_b_;
      if (seg_.length > 0 && sum_ > 0) {
        const Vec3 dw = (sum_ / static_cast<double>(seg_.m)) * (seg_.delta / seg_.length);
        g_b += dw;
        g_a -= dw;
      }
      (*grad)[j] += g_a;
      (*grad)[j + 1] += g_b;
    }
    return seg_.spacing * sum_;
  }

 private:
  const SegmentNodes& seg_;
  double sum_ = 0;
  Vec3 g_a_ = Vec3::Zero(), g_b_ = Vec3::Zero();
};

}  // namespace

double feasibility_penalty(const Scenario& s, const Waypoints& path, Waypoints* grad) {
  double total = waypoint_penalty(s, path, grad);
  const double r_u = s.uav.safe_radius;
  thread_local std::vector<std::size_t> near;
  thread_local SegmentScan scan;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const SegmentNodes seg(path[j], path[j + 1], s.evaluation.threat_step);
    const SegmentBox box(path[j], path[j + 1]);
    SegmentPenalty segment(seg);
    bool scanned = false;  // the segment's nodes computed (once, for all its zones)
    // l < R_hard only, in threat order
    threats_near_kept(s, path[j], path[j + 1], 0.0, near, [&](std::size_t o) {
      const ThreatZone& zone = s.zones[o];
      return !surely_beyond(zone, box, zone.radii.hard) &&
             !(segment_distance_lower_bound(zone, path[j], path[j + 1]) >= zone.radii.hard);
    });
    for (const std::size_t o : near) {
      const ThreatZone& zone = s.zones[o];
      const double hard = zone.radii.hard;
      // Nodes outside the range have l > R_hard (node_scan.hpp), unmeasured ones l = +inf.
      const NodeRange range = nodes_within(zone, seg, hard);
      if (range.empty()) continue;
      if (!scanned) scan.reset(seg);
      scanned = true;
      scan.for_each_distance(zone, range, [&](std::size_t k, double l) {
        if (l >= hard) return;
        const Vec3 d = scan.node(k);
        Vec3 away = d - zone.center;  // depth = hard - l, d(l)/d(node) = away / l
        if (zone.shape == ThreatShape::cylinder) away.z() = 0;
        const Vec3 ddepth = l > 0 ? Vec3(-away / l) : Vec3::Zero();
        segment.add(k, hard - l, ddepth, grad != nullptr);
      });
    }
    const Vec3 &a = path[j], &b = path[j + 1];
    const bool may_touch_ground =
        s.terrain && std::min(a.z(), b.z()) - s.terrain->max_height_in(
                                                  std::min(a.x(), b.x()), std::max(a.x(), b.x()),
                                                  std::min(a.y(), b.y()), std::max(a.y(), b.y())) <
                         r_u;
    if (may_touch_ground) {
      for (std::size_t k = 0; k <= seg.m; ++k) {
        const Vec3 d = seg.node(k);
        double dh_dx = 0, dh_dy = 0;
        const double depth = s.terrain->height(d.x(), d.y(), dh_dx, dh_dy) + r_u - d.z();
        if (depth > 0) segment.add(k, depth, Vec3(dh_dx, dh_dy, -1.0), grad != nullptr);
      }
    }
    total += segment.finish(j, grad);
  }
  return total;
}

}  // namespace sprout
