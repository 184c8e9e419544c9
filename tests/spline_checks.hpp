#pragma once
// What the B-spline suites share: random control points, sample parameters, and closeness checks.
#include <doctest/doctest.h>

#include <Eigen/Geometry>  // cross
#include <random>

#include "sprout/base/types.hpp"

namespace sprout::test {

inline Waypoints random_points(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  Waypoints points(count);
  for (Vec3& point : points) point = Vec3(coordinate(rng), coordinate(rng), coordinate(rng));
  return points;
}

inline double sample_u(std::size_t i, std::size_t n) {
  return static_cast<double>(i) / static_cast<double>(n - 1);
}

inline double distance_to_line(const Vec3& point, const Vec3& origin, const Vec3& direction) {
  return (point - origin).cross(direction.normalized()).norm();
}

inline void check_close(const Vec3& actual, const Vec3& expected, double tolerance) {
  CHECK((actual - expected).norm() <= tolerance);
}

}  // namespace sprout::test
