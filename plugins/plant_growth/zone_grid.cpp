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

}  // namespace

ZoneGrid::ZoneGrid(const Scenario& s, const std::vector<double>& reach, double cell) {
  const std::size_t n = s.zones.size();
  every_.resize(n);
  std::iota(every_.begin(), every_.end(), std::uint32_t{0});
  x0_ = s.bounds.min.x();
  y0_ = s.bounds.min.y();
  const double width = std::max(s.bounds.max.x() - x0_, 0.0);
  const double depth = std::max(s.bounds.max.y() - y0_, 0.0);
  if (!std::isfinite(width) || !std::isfinite(depth) || !(cell > 0)) return;  // every_ answers
  cell_ = std::max(cell, std::sqrt(width * depth / static_cast<double>(kMaxCells)));
  // The cells a zone covers, clamped to the grid: i0 .. i1 by x, j0 .. j1 by y.
  struct Span {
    std::size_t i0, i1, j0, j1;
  };
  std::vector<Span> spans(n);
  for (;;) {
    nx_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(width / cell_)));
    ny_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(depth / cell_)));
    std::size_t entries = 0;
    for (std::size_t o = 0; o < n; ++o) {
      const Vec3& c = s.zones[o].center;
      const double e = padded(reach[o]);
      spans[o] = e >= 0 ? Span{index(c.x() - e, x0_, nx_), index(c.x() + e, x0_, nx_),
                               index(c.y() - e, y0_, ny_), index(c.y() + e, y0_, ny_)}
                        : Span{0, nx_ - 1, 0, ny_ - 1};  // a reach not a number: everywhere
      entries += (spans[o].i1 - spans[o].i0 + 1) * (spans[o].j1 - spans[o].j0 + 1);
    }
    if (nx_ * ny_ <= kMaxCells && entries <= kMaxEntries) break;
    cell_ *= 2;  // a coarser grid: longer lists, but bounded memory
  }
  // Counted, then filled zone by zone: each cell's list comes out in threat order.
  first_.assign(nx_ * ny_ + 1, 0);
  for (const Span& sp : spans) {
    for (std::size_t j = sp.j0; j <= sp.j1; ++j) {
      for (std::size_t i = sp.i0; i <= sp.i1; ++i) ++first_[j * nx_ + i + 1];
    }
  }
  std::partial_sum(first_.begin(), first_.end(), first_.begin());
  zones_.resize(first_.back());
  std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
  for (std::size_t o = 0; o < n; ++o) {
    const Span& sp = spans[o];
    for (std::size_t j = sp.j0; j <= sp.j1; ++j) {
      for (std::size_t i = sp.i0; i <= sp.i1; ++i) {
        zones_[next[j * nx_ + i]++] = static_cast<std::uint32_t>(o);
      }
    }
  }
}

std::span<const std::uint32_t> ZoneGrid::at(double x, double y) const {
  if (first_.empty() || !std::isfinite(x) || !std::isfinite(y)) return every_;
  // Clamped as the zones' spans were: floor and clamp never reorder, so a point within a zone's
  // reach falls in a cell of its span, beyond the box too.
  const std::size_t i = index(x, x0_, nx_), j = index(y, y0_, ny_);
  const std::size_t c = j * nx_ + i;
  return {zones_.data() + first_[c], zones_.data() + first_[c + 1]};
}

std::size_t ZoneGrid::index(double v, double origin, std::size_t count) const {
  const double f = std::floor((v - origin) / cell_);
  return static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(count - 1)));
}

}  // namespace sprout::plant_growth
