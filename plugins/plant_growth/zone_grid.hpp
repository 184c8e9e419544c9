#pragma once
// Which threats can reach a point, read off a grid: the light field asks it of every cube it
// lights (is the cube inside a threat, inside which danger zone first), hundreds of times per bud,
// where even a tree query per cube would cost more than the plain loop over a few threats. Each
// cubic cell of a uniform grid over the map's box keeps, once per seeding, the zones in threat
// order whose reach meets the cell (in height too: a bud above a layer of threats asks none); a
// point's question is then a loop over its cell's list, in the order of the plain loop over every
// threat and with the same exact test, so the answers are the plain loop's.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sprout/scenario/scenario.hpp"

namespace sprout::plant_growth {

class ZoneGrid {
 public:
  // Below this many zones the light field picks the zones near a bud once per bud instead, which
  // is cheaper there. Measured (callgrind, the growth runs of `sprout plan` on the 1 km scaling
  // map, 2026-12-18): per bud / grid = 0.79 at 10 threats, 0.89 at 30 and 100, 0.99 at 300.
  static constexpr std::size_t kMinGridded = 300;

  // reach[o]: how far zone o's test can reach from its centre (a point farther than reach[o] from
  // it, horizontally, or for a sphere in height, is outside the zone for that test); a cylinder
  // reaches only its z range. cell: the cubic cells' side, widened so that the grid holds at most
  // kMaxCells cells and kMaxEntries list entries.
  // Below min_gridded zones the cells stay empty and every point gets every zone.
  ZoneGrid(const Scenario& s, const std::vector<double>& reach, double cell,
           std::size_t min_gridded = kMinGridded);

  // The zones, ascending, whose reach may hold p: every zone that holds p by its test is among
  // them (beyond the map's box too: its edge cells answer). For a non-finite point, and below
  // min_gridded zones, every zone.
  std::span<const std::uint32_t> at(const Vec3& p) const {
    if (first_.empty() || !p.allFinite()) return every_;
    const std::size_t c =
        (index(p.z(), 2) * count_[1] + index(p.y(), 1)) * count_[0] + index(p.x(), 0);
    return {zones_.data() + first_[c], zones_.data() + first_[c + 1]};
  }

  // Whether every point of the box [lo, hi] gets an empty list from at(): no zone's reach meets
  // a cell the box touches (at() clamps as this does, so a point in the box falls in one of
  // them). A row of cells along x is one stretch of the lists, so a box costs a lookup per row.
  // Below min_gridded zones: whether there are none.
  bool empty_in(const Vec3& lo, const Vec3& hi) const;

  double cell() const { return cell_; }
  // Whether the cells have lists of their own (false: every point gets every zone).
  bool gridded() const { return !first_.empty(); }

 private:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 21;
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 24;

  // The cell of v along axis a, clamped to the grid: floor and clamp never reorder, so a point
  // within a zone's reach falls in a cell of the zone's (clamped) span, beyond the box too.
  // Clamped before the truncation, which is then the floor. (Hot: a multiplication, no floor,
  // and the limit and the truncation in signed arithmetic, which x86 converts in one step.)
  std::size_t index(double v, int a) const {
    const double f = (v - origin_[a]) * inverse_;
    return static_cast<std::size_t>(static_cast<std::int64_t>(std::clamp(f, 0.0, last_[a])));
  }
  void set_counts(const std::size_t (&count)[3]) {
    for (int a = 0; a < 3; ++a) {
      count_[a] = count[a];
      last_[a] = static_cast<double>(count[a] - 1);
    }
  }

  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1, inverse_ = 1;  // inverse_ = 1 / cell_
  std::size_t count_[3] = {1, 1, 1};
  double last_[3] = {0, 0, 0};        // count_[a] - 1
  std::vector<std::uint32_t> first_;  // cell c's zones are zones_[first_[c] .. first_[c + 1])
  std::vector<std::uint32_t> zones_;
  std::vector<std::uint32_t> every_;  // 0 .. zones - 1
};

}  // namespace sprout::plant_growth
