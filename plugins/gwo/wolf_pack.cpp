#include "wolf_pack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sprout::gwo {
namespace {

// How far from `from` one can go along the horizontal direction `dir` before leaving the region's
// x-y rectangle.
double horizontal_reach(const Region& region, const Vec3& from, const Vec3& dir) {
  double reach = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (std::fabs(dir[axis]) < 1e-12) continue;
    const double bound = dir[axis] > 0 ? region.max[axis] : region.min[axis];
    reach = std::min(reach, std::max(0.0, (bound - from[axis]) / dir[axis]));
  }
  return std::isfinite(reach) ? reach : 0.0;
}

}  // namespace

Region search_region(const Scenario& scenario) {
  Region region{scenario.bounds.min, scenario.bounds.max};
  if (scenario.altitude.reference == AltitudeReference::absolute) {
    const double low = std::max(region.min.z(), scenario.altitude.min);
    const double high = std::min(region.max.z(), scenario.altitude.max);
    // validate() keeps the endpoints inside both, so the band and the box overlap; the guard only
    // keeps a hand-made scenario from producing an empty region.
    if (low <= high) {
      region.min.z() = low;
      region.max.z() = high;
    }
  }
  return region;
}

Waypoints control_points(const Scenario& scenario, const Position& wolf) {
  Waypoints points;
  points.reserve(wolf.size() + 2);
  points.push_back(scenario.start);
  points.insert(points.end(), wolf.begin(), wolf.end());
  points.push_back(scenario.target);
  return points;
}

std::vector<Position> initial_pack(const Scenario& scenario, const Region& region,
                                   std::size_t interior, std::size_t pack_size, Rng& rng) {
  const Vec3 line = scenario.target - scenario.start;
  const Vec3 middle = scenario.start + 0.5 * line;
  // The horizontal normal of the line (left of it); any horizontal axis for a vertical line.
  Vec3 normal(-line.y(), line.x(), 0);
  normal = normal.norm() > 1e-9 ? normal.normalized() : Vec3(1, 0, 0);
  const double reach_left = horizontal_reach(region, middle, normal);
  const double reach_right = horizontal_reach(region, middle, -normal);
  const std::size_t left_count = (pack_size + 1) / 2, right_count = pack_size / 2;
  const double jitter = 0.25 * line.norm() / static_cast<double>(interior + 1);

  std::vector<Position> pack(pack_size, Position(interior));
  for (std::size_t w = 0; w < pack_size; ++w) {
    const bool left = w % 2 == 0;
    // Stratified: the k-th wolf of a side draws its amplitude from the k-th of `count` equal
    // slices of [0, reach], so that one pack holds tight and wide detours alike.
    const double stratum = static_cast<double>(w / 2) + rng.uniform();
    const double lateral = left ? reach_left * stratum / static_cast<double>(left_count)
                                : -reach_right * stratum / static_cast<double>(right_count);
    const double vertical = rng.uniform(region.min.z() - middle.z(), region.max.z() - middle.z());
    for (std::size_t i = 0; i < interior; ++i) {
      const double u = static_cast<double>(i + 1) / static_cast<double>(interior + 1);
      const double bulge = std::sin(std::numbers::pi * u);
      Vec3 p = scenario.start + u * line + bulge * (lateral * normal + Vec3(0, 0, vertical));
      for (int axis = 0; axis < 3; ++axis) p[axis] += rng.uniform(-jitter, jitter);
      pack[w][i] = region.clamp(p);
    }
  }
  return pack;
}

Position move_wolf(const Position& wolf, const Position& alpha, const Position& beta,
                   const Position& delta, double a, double max_step, const Region& region,
                   Rng& rng) {
  Position moved(wolf.size());
  for (std::size_t i = 0; i < wolf.size(); ++i) {
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis) {
      const double x = wolf[i][axis];
      double sum = 0;
      for (const Position* leader : {&alpha, &beta, &delta}) {
        const double l = (*leader)[i][axis];
        const double big_a = 2 * a * rng.uniform() - a;  // eq. 3.3
        const double big_c = 2 * rng.uniform();          // eq. 3.4
        sum += l - big_a * std::fabs(big_c * l - x);     // eqs. 3.5-3.6
      }
      double step = sum / 3 - x;  // eq. 3.7
      // The paper's "maximum search step" of 30: no coordinate moves further in one iteration.
      if (max_step > 0) step = std::clamp(step, -max_step, max_step);
      p[axis] = x + step;
    }
    moved[i] = region.clamp(p);
  }
  return moved;
}

}  // namespace sprout::gwo
