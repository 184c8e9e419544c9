#pragma once
// The search range of the light field (paper eq. 13): the cubes of side `bond` whose centres lie
// within d of a bud, as offsets from it, and for a spread of directions the order in which to
// visit them so that the cubes nearest a light source in that direction come first. Built once
// per seeding and shared by every growth run.
#include <cstdint>
#include <vector>

#include "sprout/base/types.hpp"

namespace sprout::plant_growth {

class CubeLattice {
 public:
  // Offsets (i+0.5, j+0.5, k+0.5) * bond for i, j, k in [-n, n-1], n = floor(d / bond + 0.5),
  // kept when within d of the bud, in i, j, k order.
  CubeLattice(double search_radius, double bond);

  double search_radius() const { return radius_; }
  std::size_t size() const { return offsets_.size(); }
  const Vec3& offset(std::size_t cube) const { return offsets_[cube]; }
  // Cubes with the same (i, j) stand over the same ground: their column, 0 .. columns() - 1.
  std::uint32_t column(std::size_t cube) const { return column_[cube]; }
  std::size_t columns() const { return columns_; }
  // The lattice direction closest to `toward`, a unit vector.
  std::size_t nearest_direction(const Vec3& toward) const;
  const Vec3& direction(std::size_t d) const { return directions_[d]; }
  // Every cube, by falling offset along direction d, and those offsets (along(d)[i] is the offset
  // of order(d)[i] along it).
  const std::vector<std::uint32_t>& order(std::size_t d) const { return orders_[d]; }
  const std::vector<double>& along(std::size_t d) const { return along_[d]; }

 private:
  static constexpr std::size_t kDirections = 64;
  double radius_;
  std::vector<Vec3> offsets_;
  std::vector<std::uint32_t> column_;
  std::size_t columns_ = 0;
  std::vector<Vec3> directions_;  // a Fibonacci lattice on the unit sphere
  std::vector<std::vector<std::uint32_t>> orders_;
  std::vector<std::vector<double>> along_;
};

}  // namespace sprout::plant_growth
