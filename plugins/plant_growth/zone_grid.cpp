#include "plant_growth/zone_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sprout::plant_growth {
namespace {

// A zone's reach is widened by this share (and a micrometre) before it is laid on the grid, so
// that round-off in a caller's distance can never reach a zone its cell's list left out.
constexpr double kRelativePad = 1e-9;
constexpr double kAbsolutePad = 1e-6;

double padded(double reach) {
  return reach * (1 + kRelativePad) + kAbsolutePad;
}

// The heights zone o's test can reach: a sphere's ball, a cylinder's z range (outside it the
// distance is not defined and the zone holds nothing).
void heights(const ThreatZone& zone, double e, double& lo, double& hi) {
  if (zone.shape == ThreatShape::sphere) {
    lo = zone.center.z() - e;
    hi = zone.center.z() + e;
  } else {
    lo = zone.z_min - padded(std::fabs(zone.z_min) * kRelativePad);
    hi = zone.z_max + padded(std::fabs(zone.z_max) * kRelativePad);
  }
}

}  // namespace

ZoneGrid::ZoneGrid(const Scenario& s, const std::vector<double>& reach, double cell,
                   std::size_t min_gridded) {
  const std::size_t n = s.zones.size();
  every_.resize(n);
  std::iota(every_.begin(), every_.end(), std::uint32_t{0});
  origin_ = s.bounds.min;
  const Vec3 size = (s.bounds.max - s.bounds.min).cwiseMax(0.0);
  if (n < min_gridded || !size.allFinite() || !(cell > 0)) return;  // every_ answers
  cell_ = std::max(cell, std::cbrt(size.prod() / static_cast<double>(kMaxCells)));
  // The cells a zone covers, clamped to the grid: lo[a] .. hi[a] along axis a.
  struct Span {
    std::size_t lo[3], hi[3];
    std::size_t cells() const {
      return (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
    }
  };
  std::vector<Span> spans(n);
  for (;;) {
    inverse_ = 1 / cell_;
    std::size_t count[3];
    for (int a = 0; a < 3; ++a) {
      count[a] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(size[a] / cell_)));
    }
    set_counts(count);
    std::size_t entries = 0;
    for (std::size_t o = 0; o < n; ++o) {
      const Vec3& c = s.zones[o].center;
      const double e = padded(reach[o]);
      double z_lo = 0, z_hi = 0;
      heights(s.zones[o], e, z_lo, z_hi);
      Span& sp = spans[o];
      if (e >= 0 && z_lo <= z_hi) {
        const double lo[3] = {c.x() - e, c.y() - e, z_lo}, hi[3] = {c.x() + e, c.y() + e, z_hi};
        for (int a = 0; a < 3; ++a) {
          sp.lo[a] = index(lo[a], a);
          sp.hi[a] = index(hi[a], a);
        }
      } else {  // a reach or range not a number: everywhere
        for (int a = 0; a < 3; ++a) {
          sp.lo[a] = 0;
          sp.hi[a] = count_[a] - 1;
        }
      }
      entries += sp.cells();
    }
    if (count_[0] * count_[1] * count_[2] <= kMaxCells && entries <= kMaxEntries) break;
    cell_ *= 2;  // a coarser grid: longer lists, but bounded memory
  }
  // Counted, then filled zone by zone: each cell's list comes out in threat order.
  const auto each_cell = [this](const Span& sp, auto&& f) {
    for (std::size_t k = sp.lo[2]; k <= sp.hi[2]; ++k) {
      for (std::size_t j = sp.lo[1]; j <= sp.hi[1]; ++j) {
        for (std::size_t i = sp.lo[0]; i <= sp.hi[0]; ++i) f((k * count_[1] + j) * count_[0] + i);
      }
    }
  };
  first_.assign(count_[0] * count_[1] * count_[2] + 1, 0);
  for (const Span& sp : spans) each_cell(sp, [&](std::size_t c) { ++first_[c + 1]; });
  std::partial_sum(first_.begin(), first_.end(), first_.begin());
  zones_.resize(first_.back());
  std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
  for (std::size_t o = 0; o < n; ++o) {
    each_cell(spans[o], [&](std::size_t c) { zones_[next[c]++] = static_cast<std::uint32_t>(o); });
  }
}

bool ZoneGrid::empty_in(const Vec3& lo, const Vec3& hi) const {
  if (first_.empty()) return every_.empty();
  if (!lo.allFinite() || !hi.allFinite()) return zones_.empty();
  const std::size_t i0 = index(lo.x(), 0), i1 = index(hi.x(), 0);
  for (std::size_t k = index(lo.z(), 2); k <= index(hi.z(), 2); ++k) {
    for (std::size_t j = index(lo.y(), 1); j <= index(hi.y(), 1); ++j) {
      const std::size_t row = (k * count_[1] + j) * count_[0];
      if (first_[row + i1 + 1] != first_[row + i0]) return false;
    }
  }
  return true;
}

}  // namespace sprout::plant_growth
