#include "sprout/objective/node_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sprout {
namespace {

// The range's radius is widened by this share of the geometry's scale and a micrometre: the
// nodes' and the distances' round-off is below 1e-15 of that scale, so a node the widened range
// leaves out is farther than r by a wide margin.
constexpr double kRelativePad = 1e-9;
constexpr double kAbsolutePad = 1e-6;
// Two more nodes at each end cover the round-off of the line parameter (far below a node).
constexpr double kExtraNodes = 2;
// Beyond this scale (m) the pads above are no longer safe bounds; such paths stray far outside
// any map, and are measured node by node.
constexpr double kFarOff = 1e7;
// A segment of at most this many steps is measured whole: finding its range would cost more than
// measuring the nodes it leaves out (a 100-waypoint path across a 1 km map has 10-step segments).
constexpr std::size_t kWholeSteps = 24;
// A segment with more nodes than this is not buffered (a stray path's segment may have millions):
// its nodes are computed where they are measured, in the same arithmetic.
constexpr std::size_t kMaxBuffered = std::size_t{1} << 16;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The segment's direction and the zone's centre from its first node, in the plane the zone
// measures in (horizontal for a cylinder).
struct Frame {
  Vec3 d, w;
  double dd;     // |d|^2
  double scale;  // |a| + |delta| + |centre|: the size of the coordinates involved
  bool usable;   // finite, near enough, and with extent across the zone's axis
};

Frame frame_of(const ThreatZone& zone, const SegmentNodes& seg) {
  Frame f;
  f.d = seg.delta;
  f.w = zone.center - seg.a;
  if (zone.shape == ThreatShape::cylinder) {
    f.d.z() = 0;
    f.w.z() = 0;
  }
  f.dd = f.d.squaredNorm();
  // Sums of magnitudes: at least the norms, and no roots.
  f.scale = seg.a.cwiseAbs().sum() + seg.delta.cwiseAbs().sum() + zone.center.cwiseAbs().sum();
  // A segment of (almost) no extent has one step (m = 1): both of its nodes are measured.
  f.usable = std::isfinite(f.scale) && f.scale < kFarOff && f.dd > 1e-12 * (1 + f.scale * f.scale);
  return f;
}

NodeRange every_node(const SegmentNodes& seg) {
  return NodeRange{0, seg.m};
}

}  // namespace

NodeRange nodes_within(const ThreatZone& zone, const SegmentNodes& seg, double r) {
  if (seg.m <= kWholeSteps) return every_node(seg);
  const Frame f = frame_of(zone, seg);
  if (!f.usable || !(r < kInf)) return every_node(seg);
  const double m = static_cast<double>(seg.m);
  // The line a + t d comes within R of the centre for t in tc +- half, R the widened radius.
  const double tc = f.w.dot(f.d) / f.dd;
  const double perp2 = (f.w - tc * f.d).squaredNorm();
  const double wide = std::max(r, 0.0) + kRelativePad * (std::max(r, 0.0) + f.scale) + kAbsolutePad;
  const double room = wide * wide - perp2;
  NodeRange range;
  if (!(room >= 0)) {
    range.lo = 1;  // empty
    range.hi = 0;
    return range;
  }
  const double half = std::sqrt(room / f.dd);
  const double lo = std::floor((tc - half) * m) - kExtraNodes;
  const double hi = std::ceil((tc + half) * m) + kExtraNodes;
  if (hi < 0 || lo > m) {
    range.lo = 1;
    range.hi = 0;
    return range;
  }
  range.lo = lo <= 0 ? 0 : static_cast<std::size_t>(lo);
  range.hi = hi >= m ? seg.m : static_cast<std::size_t>(hi);
  return range;
}

std::size_t nearest_node(const ThreatZone& zone, const SegmentNodes& seg) {
  if (seg.m <= kWholeSteps) return 0;  // every node is measured anyway
  const Frame f = frame_of(zone, seg);
  if (!f.usable) return 0;
  const double m = static_cast<double>(seg.m);
  return static_cast<std::size_t>(std::clamp(std::round(f.w.dot(f.d) / f.dd * m), 0.0, m));
}

void SegmentScan::reset(const SegmentNodes& seg) {
  seg_ = seg;
  buffered_ = seg.m < kMaxBuffered;
  if (!buffered_) return;
  const std::size_t n = seg.m + 1;
  if (x_.size() < n) {
    x_.resize(n);
    y_.resize(n);
    z_.resize(n);
  }
  const double m = static_cast<double>(seg.m);
  const double ax = seg.a.x(), ay = seg.a.y(), az = seg.a.z();
  const double dx = seg.delta.x(), dy = seg.delta.y(), dz = seg.delta.z();
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / m;  // SegmentNodes::t, then a + t delta
    x_[k] = ax + t * dx;
    y_[k] = ay + t * dy;
    z_[k] = az + t * dz;
  }
}

Vec3 SegmentScan::node(std::size_t k) const {
  return buffered_ ? Vec3(x_[k], y_[k], z_[k]) : seg_.node(k);
}

double SegmentScan::distance(const ThreatZone& zone, std::size_t k) const {
  double l = 0;
  return zone.distance(node(k), l) ? l : kInf;
}

const double* SegmentScan::block(const ThreatZone& zone, std::size_t lo, std::size_t hi) {
  if (l_.size() < kBlock) l_.resize(kBlock);
  double* l = l_.data();
  const std::size_t n = hi - lo + 1;
  if (!buffered_) {
    for (std::size_t i = 0; i < n; ++i) l[i] = distance(zone, lo + i);
    return l;
  }
  const double cx = zone.center.x(), cy = zone.center.y(), cz = zone.center.z();
  const double *x = x_.data() + lo, *y = y_.data() + lo, *z = z_.data() + lo;
  if (zone.shape == ThreatShape::sphere) {
    // |p - c| as Eigen's norm() takes it: sqrt((dx^2 + dy^2) + dz^2). Two passes, so that the
    // first vectorises and the second is one packed root per two nodes.
    for (std::size_t i = 0; i < n; ++i) {
      const double ex = x[i] - cx, ey = y[i] - cy, ez = z[i] - cz;
      l[i] = ex * ex + ey * ey + ez * ez;
    }
    std::size_t i = 0;
#if defined(__SSE2__)
    for (; i + 2 <= n; i += 2) _mm_storeu_pd(l + i, _mm_sqrt_pd(_mm_loadu_pd(l + i)));
#endif
    for (; i < n; ++i) l[i] = std::sqrt(l[i]);
    return l;
  }
  const double z_min = zone.z_min, z_max = zone.z_max;
  for (std::size_t i = 0; i < n; ++i) {
    l[i] = (z[i] < z_min || z[i] > z_max) ? kInf : std::hypot(x[i] - cx, y[i] - cy);
  }
  return l;
}

}  // namespace sprout
