#pragma once
// The exact evaluation's inner loop: per segment and threat zone, the distances l_k of the check
// nodes (cost-model §3) that Z3 (paper eqs. 6-8) and the collision test (eq. 7, cost-model §5)
// read. At thousands of threats that loop is most of an evaluation, so it is made cheap without
// changing one bit of any result:
// - a segment's nodes are computed once, not once per zone, in exactly SegmentNodes::node's
//   arithmetic, and laid out by coordinate so that the distance pass vectorises;
// - per zone only a range of nodes is measured: those where the segment's line comes within the
//   radius the caller asks about, widened by a margin far beyond round-off; every node outside
//   it is provably farther;
// - the zone's shape is decided once per range, not per node.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/threat.hpp"

namespace sprout {

// Check nodes k = lo..hi of a segment (none when lo > hi).
struct NodeRange {
  std::size_t lo = 0, hi = 0;
  bool empty() const { return lo > hi; }
};

// The nodes of seg that may measure l <= r from zone: every node outside the range measures
// l > r (l as ThreatZone::distance computes it, a cylinder's z limits ignored, so that a node the
// zone does not measure may lie inside). r may be +inf (every node). Non-finite or far-off
// geometry, a segment with no extent across the zone's axis, and a short segment (a few steps)
// give every node.
NodeRange nodes_within(const ThreatZone& zone, const SegmentNodes& seg, double r);

// The node nearest to where the segment's line comes closest to the zone (0 where nodes_within
// gives every node): one node, measured first, gives a pair's search for a minimum its bound.
std::size_t nearest_node(const ThreatZone& zone, const SegmentNodes& seg);

// The box a segment [a, b] spans and the size of its end coordinates, computed once per segment
// for surely_beyond()'s test of every zone the index answers (thousands at a time).
struct SegmentBox {
  Vec3 lo, hi;
  double scale;  // |a|_1 + |b|_1
  SegmentBox(const Vec3& a, const Vec3& b)
      : lo(a.cwiseMin(b)), hi(a.cwiseMax(b)), scale(a.cwiseAbs().sum() + b.cwiseAbs().sum()) {}
};

// Whether segment_distance_lower_bound(zone, a, b) is surely >= r, decided without it: the
// distance from the zone's centre to the box the segment spans (horizontal for a cylinder) is at
// most the distance to the segment, and beyond r by a pad far above both computations' round-off.
// False when in doubt (and for non-finite input). A caller that skips a pair on
// `segment_distance_lower_bound(...) >= r` may skip it on this first: at thousands of threats most
// of the index's answer is beyond reach, and this test is a few comparisons instead of a root and
// a division.
inline bool surely_beyond(const ThreatZone& zone, const SegmentBox& box, double r) {
  const Vec3& c = zone.center;
  const double scale = box.scale + c.cwiseAbs().sum();
  // A finite scale makes every coordinate finite, so the gaps below are plain numbers (no NaN for
  // std::max to order).
  if (!std::isfinite(scale)) return false;
  const auto gap = [](double lo, double hi, double x) {
    return std::max(std::max(lo - x, x - hi), 0.0);
  };
  const double gx = gap(box.lo.x(), box.hi.x(), c.x());
  const double gy = gap(box.lo.y(), box.hi.y(), c.y());
  const double gz = zone.shape == ThreatShape::cylinder ? 0.0 : gap(box.lo.z(), box.hi.z(), c.z());
  const double wide = r + 1e-9 * (std::fabs(r) + scale) + 1e-6;
  return gx * gx + gy * gy + gz * gz > wide * wide;
}

inline bool surely_beyond(const ThreatZone& zone, const Vec3& a, const Vec3& b, double r) {
  return surely_beyond(zone, SegmentBox(a, b), r);
}

// One segment's check nodes, and their distances to one zone at a time. Reused across segments
// and calls (a thread_local in its callers), so that an evaluation allocates nothing once warm.
class SegmentScan {
 public:
  // Computes the nodes of seg: x_k = a.x + (k/m) delta.x, as SegmentNodes::node.
  void reset(const SegmentNodes& seg);

  // Calls f(k, l_k) for k in range, ascending, l_k as zone.distance computes it, or +inf for a
  // node the zone does not measure (a cylinder's outside its z limits): +inf stands in for "skip
  // the node" in the callers' tests, as it is never below a radius and never lowers a minimum.
  // The distances are taken a block at a time, in a pass that vectorises.
  template <class F>
  void for_each_distance(const ThreatZone& zone, const NodeRange& range, F&& f) {
    if (range.empty()) return;
    for (std::size_t lo = range.lo;; lo += kBlock) {
      const std::size_t hi = std::min(range.hi, lo + (kBlock - 1));
      const double* l = block(zone, lo, hi);
      for (std::size_t k = lo; k <= hi; ++k) f(k, l[k - lo]);
      if (hi == range.hi) return;
    }
  }
  // l of node k alone (as for_each_distance()).
  double distance(const ThreatZone& zone, std::size_t k) const;

  // Node k, equal to SegmentNodes::node(k).
  Vec3 node(std::size_t k) const;

 private:
  static constexpr std::size_t kBlock = 1024;
  // l_k for k = lo..hi (at most kBlock), at [k - lo] of the block returned.
  const double* block(const ThreatZone& zone, std::size_t lo, std::size_t hi);

  SegmentNodes seg_{Vec3::Zero(), Vec3::Zero(), 1.0};
  bool buffered_ = false;  // nodes in x_, y_, z_ (else computed where measured)
  std::vector<double> x_, y_, z_, l_;
};

}  // namespace sprout
