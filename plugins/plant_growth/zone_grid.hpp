#pragma once
// Which threats can reach a point, read off a grid: the light field asks it of every cube it
// lights (is the cube inside a threat, inside which danger zone first), hundreds of times per bud,
// where even a tree query per cube would cost more than the plain loop over a few threats. Each
// cell of a uniform horizontal grid over the map keeps, once per seeding, the zones in threat
// order whose reach meets the cell; a point's question is then a loop over its cell's list, in the
// order of the plain loop over every threat and with the same exact test, so the answers are the
// plain loop's.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sprout/scenario/scenario.hpp"

namespace sprout::plant_growth {

class ZoneGrid {
 public:
  // reach[o]: how far, horizontally, zone o's test can reach from its centre (a point farther
  // than reach[o] from it horizontally is outside the zone for that test). cell: the cells' side,
  // widened so that the grid holds at most kMaxCells cells and kMaxEntries list entries.
  ZoneGrid(const Scenario& s, const std::vector<double>& reach, double cell);

  // The zones, ascending, whose reach may hold a point at (x, y): every zone within its reach of
  // the point horizontally is among them (beyond the map's box too: its edge cells answer). For a
  // non-finite point, every zone.
  std::span<const std::uint32_t> at(double x, double y) const;

  double cell() const { return cell_; }

 private:
  static constexpr std::size_t kMaxCells = std::size_t{1} << 20;
  static constexpr std::size_t kMaxEntries = std::size_t{1} << 25;
  // The cell of v along one axis, clamped to the grid's count cells.
  std::size_t index(double v, double origin, std::size_t count) const;

  double x0_ = 0, y0_ = 0, cell_ = 1;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> first_;  // cell c's zones are zones_[first_[c] .. first_[c + 1])
  std::vector<std::uint32_t> zones_;
  std::vector<std::uint32_t> every_;  // 0 .. zones - 1
};

}  // namespace sprout::plant_growth
