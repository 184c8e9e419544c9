#pragma once
// Shade avoidance, sprout's route exploration for plant growth (an extension; docs/algorithms.md).
// A plant grown in a neighbour's shade turns away from it toward open light. Here the paths that
// already hold a route cast a shade: the corridor within `width` of each, in 3-D. A growth run in
// that shade sees those corridors dimmed and grows through another one, so that the seeding
// reaches routes beside the brightest. Near the start and the target, where every route must
// pass, nothing is shaded.
#include <cstdint>
#include <vector>

#include "sprout/scenario.hpp"
#include "sprout/types.hpp"

namespace sprout::plant_growth {

class RouteShade {
 public:
  // A grid over the scenario's box with cells of about width / 2 (coarser on a box so large that
  // the grid would pass 2^22 cells). Throws std::invalid_argument unless width > 0 and finite.
  RouteShade(const Scenario& scenario, double width);

  void clear();
  // Shades the corridor within `width` of a path (outside 2 * width of the start and target).
  void add(const Waypoints& path);
  bool empty() const { return marked_.empty(); }
  // Whether p lies in a shaded cell.
  bool covers(const Vec3& p) const {
    // Truncation is floor for the non-negative; anything below the box's corner is outside.
    const Vec3 q = (p - origin_) / cell_;
    if (!(q.x() >= 0 && q.y() >= 0 && q.z() >= 0)) return false;
    const auto x = static_cast<std::int64_t>(q.x()), y = static_cast<std::int64_t>(q.y()),
               z = static_cast<std::int64_t>(q.z());
    if (x >= nx_ || y >= ny_ || z >= nz_) return false;
    return shaded_[static_cast<std::size_t>((z * ny_ + y) * nx_ + x)] != 0;
  }

 private:
  void mark_around(const Vec3& p);

  Vec3 origin_, start_, target_;
  double width_, cell_;
  std::int64_t nx_, ny_, nz_;
  std::vector<std::uint8_t> shaded_;
  std::vector<std::size_t> marked_;  // the shaded cells, so that clear() touches only those
};

}  // namespace sprout::plant_growth
