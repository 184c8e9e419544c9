#include "sprout/pipeline/initial_detours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sprout {
namespace {

// The interval of s for which `from + s * direction` stays inside [lo, hi] on the axes given.
void clip_ray(const Vec3& from, const Vec3& direction, const Vec3& lo, const Vec3& hi, int axes,
              double& s_min, double& s_max) {
  s_min = -std::numeric_limits<double>::infinity();
  s_max = std::numeric_limits<double>::infinity();
  for (int a = 0; a < axes; ++a) {
    if (std::fabs(direction[a]) < 1e-12) continue;
    double s0 = (lo[a] - from[a]) / direction[a], s1 = (hi[a] - from[a]) / direction[a];
    if (s0 > s1) std::swap(s0, s1);
    s_min = std::max(s_min, s0);
    s_max = std::min(s_max, s1);
  }
  if (!(s_min <= s_max)) s_min = s_max = 0;
}

}  // namespace

std::vector<std::vector<double>> initial_detours(const FlatObjective& flat, std::size_t count,
                                                 double jitter, Rng& rng) {
  const Scenario& s = flat.objective().scenario();
  const Vec3 lo = s.bounds.min, hi = s.bounds.max, extent = hi - lo;
  const Vec3 middle = 0.5 * (s.start + s.target);

  // Sideways: horizontal and normal to the line (the x axis when the line is vertical).
  const Vec3 along = s.target - s.start;
  Vec3 side(-along.y(), along.x(), 0);
  side = side.norm() > 1e-9 ? side.normalized() : Vec3::UnitX();
  double side_min = 0, side_max = 0;
  clip_ray(middle, side, lo, hi, 2, side_min, side_max);

  // Vertically: below an absolute altitude band every path is infeasible, so no detour starts
  // there; a terrain-relative band has no single height to clip to.
  double z_lo = lo.z(), z_hi = hi.z();
  if (s.altitude.reference == AltitudeReference::absolute) {
    z_lo = std::max(z_lo, s.altitude.min);
    z_hi = std::min(z_hi, s.altitude.max);
    if (z_lo > z_hi) z_lo = lo.z(), z_hi = hi.z();
  }

  const std::size_t m = flat.basis().control_points();
  std::vector<std::vector<double>> positions;
  positions.reserve(count);
  for (std::size_t p = 0; p < count; ++p) {
    const Vec3 detour =
        rng.uniform(side_min, side_max) * side + Vec3(0, 0, rng.uniform(z_lo, z_hi) - middle.z());
    std::vector<double> x(flat.dimension());
    for (std::size_t i = 1; i + 1 < m; ++i) {
      const double u = static_cast<double>(i) / static_cast<double>(m - 1);
      Vec3 c = s.start + u * along + std::sin(std::numbers::pi * u) * detour;
      for (int a = 0; a < 3; ++a) {
        c[a] = std::clamp(c[a] + jitter * extent[a] * rng.normal(), lo[a], hi[a]);
        x[3 * (i - 1) + static_cast<std::size_t>(a)] = c[a];
      }
    }
    positions.push_back(std::move(x));
  }
  return positions;
}

}  // namespace sprout
