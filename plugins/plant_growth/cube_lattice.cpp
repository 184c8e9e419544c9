#include "plant_growth/cube_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace sprout::plant_growth {

CubeLattice::CubeLattice(double search_radius, double bond) : radius_(search_radius) {
  const int n = static_cast<int>(std::floor(search_radius / bond + 0.5));
  const double d2 = search_radius * search_radius;
  for (int i = -n; i < n; ++i) {
    for (int j = -n; j < n; ++j) {
      const std::size_t before = offsets_.size();
      for (int k = -n; k < n; ++k) {
        const Vec3 offset((i + 0.5) * bond, (j + 0.5) * bond, (k + 0.5) * bond);
        if (offset.squaredNorm() <= d2) {
          offsets_.push_back(offset);
          column_.push_back(static_cast<std::uint32_t>(columns_));
        }
      }
      if (offsets_.size() > before) ++columns_;
    }
  }
  // Directions spread evenly over the sphere; each orders the cubes by how far they lie along it.
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (std::size_t d = 0; d < kDirections; ++d) {
    const double z = 1.0 - 2.0 * (static_cast<double>(d) + 0.5) / kDirections;
    const double r = std::sqrt(1.0 - z * z), phi = golden * static_cast<double>(d);
    const Vec3 along(r * std::cos(phi), r * std::sin(phi), z);
    directions_.push_back(along);
    std::vector<std::uint32_t> order(offsets_.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return offsets_[a].dot(along) > offsets_[b].dot(along);
    });
    std::vector<double> along_it;
    for (std::uint32_t c : order) along_it.push_back(offsets_[c].dot(along));
    orders_.push_back(std::move(order));
    along_.push_back(std::move(along_it));
  }
}

std::size_t CubeLattice::nearest_direction(const Vec3& toward) const {
  std::size_t lead = 0;
  for (std::size_t d = 1; d < kDirections; ++d) {
    if (directions_[d].dot(toward) > directions_[lead].dot(toward)) lead = d;
  }
  return lead;
}

}  // namespace sprout::plant_growth
