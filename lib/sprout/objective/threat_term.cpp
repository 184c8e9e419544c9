// Z3, paper eqs. 6-8, with the cost-model's trapezoid weights for C_d (cost-model §4).
#include <cmath>

#include "sprout/base/smooth.hpp"
#include "sprout/objective/node_scan.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/threats_near_kept.hpp"

namespace sprout {

double ThreatTerm::value(const Scenario& s, const Waypoints& path) const {
  const double step = s.evaluation.threat_step;
  double total = 0;
  thread_local std::vector<std::size_t> near;
  thread_local SegmentScan scan;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const SegmentNodes seg(path[j], path[j + 1], step);
    const SegmentBox box(path[j], path[j + 1]);
    bool scanned = false;  // the segment's nodes computed (once, for all its zones)
    // Only a zone whose danger radius reaches the segment pays (l < L); in threat order.
    threats_near_kept(s, path[j], path[j + 1], 0.0, near, [&](std::size_t o) {
      const ThreatZone& zone = s.zones[o];
      const double L = zone.radii.danger;
      return !surely_beyond(zone, box, L) &&
             !(segment_distance_lower_bound(zone, path[j], path[j + 1]) >= L);
    });
    for (const std::size_t o : near) {
      const ThreatZone& zone = s.zones[o];
      const double L = zone.radii.danger;
      // The nodes outside the range measure l > L: they are not in-zone (node_scan.hpp).
      const NodeRange range = nodes_within(zone, seg, L);
      if (range.empty()) continue;
      if (!scanned) scan.reset(seg);
      scanned = true;
      std::size_t first = 0, last = 0;
      bool any = false;
      double c_d = 0;  // eq. 7: sum of w_k (L - l_k) over the in-zone nodes, in node order
      scan.for_each_distance(zone, range, [&](std::size_t k, double l) {
        if (!(l < L)) return;
        if (!any) first = k;
        any = true;
        last = k;
        c_d += seg.weight(k) * (L - l);
      });
      if (!any) continue;
      // eq. 6: C_t = |d_last - d_first| / v_u; the nodes lie on a line, so this is their count
      // of steps times the spacing.
      double c_t = static_cast<double>(last - first) * seg.spacing / s.uav.speed;
      total += c_t + c_d;  // eq. 8
    }
  }
  return total;
}

// Smooth Z3: each node pays w_k [hinge(L - l_k) + step(L - l_k) / v_u], where hinge and step are
// the C1 blends of smooth.hpp over +-threat_smoothing. Summing step() along the segment measures
// the in-zone length, which is C_t * v_u up to one node spacing; the hinge sum is C_d. The node
// count m of each segment is held fixed in the derivative (it changes only in steps).
double ThreatTerm::surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const {
  const double step = s.evaluation.threat_step;
  const double tau = options_.threat_smoothing;
  const double inv_v = 1.0 / s.uav.speed;
  double total = 0;
  thread_local std::vector<std::size_t> near;
  thread_local SegmentScan scan;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const SegmentNodes seg(path[j], path[j + 1], step);
    const SegmentBox box(path[j], path[j + 1]);
    bool scanned = false;  // the segment's nodes computed (once, for all its zones)
    const double inv_m = 1.0 / static_cast<double>(seg.m);
    // The blends reach tau beyond L (l < L + tau); in threat order.
    threats_near_kept(s, path[j], path[j + 1], tau, near, [&](std::size_t o) {
      const ThreatZone& zone = s.zones[o];
      const double reach = zone.radii.danger + tau;
      return !surely_beyond(zone, box, reach) &&
             !(segment_distance_lower_bound(zone, path[j], path[j + 1]) >= reach);
    });
    for (const std::size_t o : near) {
      const ThreatZone& zone = s.zones[o];
      const double L = zone.radii.danger;
      // A node outside the range has l > L + tau, where both blends and their slopes are 0 (and
      // so does a node the zone does not measure, at l = +inf): it adds nothing.
      // The pair still adds its (zero) share below, as the plain loop does.
      const NodeRange range = nodes_within(zone, seg, L + tau);
      if (!range.empty() && !scanned) {
        scan.reset(seg);
        scanned = true;
      }
      double weighted_sum = 0;  // sum of c_k F(l_k), c_k = 1/2 at the ends, 1 inside
      Vec3 g_a = Vec3::Zero(), g_b = Vec3::Zero();
      scan.for_each_distance(zone, range, [&](std::size_t k, double l) {
        double dh = 0, ds = 0;
        const double f = smooth::hinge(L - l, tau, dh) + smooth::step(L - l, tau, ds) * inv_v;
        if (f == 0 && dh == 0 && ds == 0) return;
        const Vec3 d = scan.node(k);
        const double c = (k == 0 || k == seg.m) ? 0.5 : 1.0;
        weighted_sum += c * f;
        if (grad && l > 0) {
          Vec3 dl_dd = d - zone.center;
          if (zone.shape == ThreatShape::cylinder) dl_dd.z() = 0;
          dl_dd /= l;
          const double df_dl = -(dh + ds * inv_v);
          const Vec3 g = (c * seg.spacing * df_dl) * dl_dd;
          const double t = seg.t(k);
          g_a += (1 - t) * g;
          g_b += t * g;
        }
      });
      total += seg.spacing * weighted_sum;
      if (grad && weighted_sum != 0 && seg.length > 0) {
        // d(spacing)/dB = u/m and d(spacing)/dA = -u/m, u the segment's unit direction.
        const Vec3 u = seg.delta / seg.length;
        g_b += weighted_sum * inv_m * u;
        g_a -= weighted_sum * inv_m * u;
      }
      if (grad) {
        (*grad)[j] += g_a;
        (*grad)[j + 1] += g_b;
      }
    }
  }
  return total;
}

}  // namespace sprout
