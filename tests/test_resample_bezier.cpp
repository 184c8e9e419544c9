// The arc-length resampler and the Bezier smoother (eq. 29). Expected values come from the
// mathematics (equal spacing, the Bernstein formula), never from a run of the implementation.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "spline_checks.hpp"
#include "sprout/path/bspline.hpp"

namespace sprout {
namespace {

using test::check_close;
using test::distance_to_line;
using test::random_points;
using test::sample_u;

}  // namespace

TEST_CASE("resample_by_arc_length gives equal spacing and exact ends") {
  // An L: 3 along x then 4 along y, with a repeated vertex and uneven vertex spacing; the arc
  // coordinate of a point on it is x on the first leg and 3 + y on the second.
  const Waypoints polyline = {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(2.5, 0, 0), Vec3(2.5, 0, 0),
                              Vec3(3, 0, 0), Vec3(3, 0.3, 0), Vec3(3, 3.9, 0), Vec3(3, 4, 0)};
  auto arc_coordinate = [](const Vec3& p) { return p.y() == 0.0 ? p.x() : 3.0 + p.y(); };
  for (std::size_t count : {2u, 3u, 8u, 15u, 101u}) {
    CAPTURE(count);
    const Waypoints resampled = resample_by_arc_length(polyline, count);
    REQUIRE(resampled.size() == count);
    CHECK(resampled.front() == polyline.front());
    CHECK(resampled.back() == polyline.back());
    const double spacing = 7.0 / static_cast<double>(count - 1);
    for (std::size_t i = 0; i < count; ++i) {
      CAPTURE(i);
      const Vec3& p = resampled[i];
      CHECK(p.allFinite());
      CHECK(p.z() == 0.0);
      CHECK((p.y() == 0.0 || std::abs(p.x() - 3.0) <= 1e-12));  // on the polyline
      if (i > 0) {
        CHECK(std::abs(arc_coordinate(p) - arc_coordinate(resampled[i - 1]) - spacing) <= 1e-9);
      }
    }
  }
}

TEST_CASE("resample_by_arc_length handles repeated and zero-length polylines") {
  const Vec3 a(1, 2, 3);
  const Vec3 b(4, 6, 3);  // |b - a| = 5
  const Waypoints repeated = {a, a, a, b, b, b};
  const Waypoints resampled = resample_by_arc_length(repeated, 6);
  REQUIRE(resampled.size() == 6);
  for (std::size_t i = 0; i < resampled.size(); ++i) {
    CAPTURE(i);
    CHECK(resampled[i].allFinite());
    check_close(resampled[i], a + sample_u(i, 6) * (b - a), 1e-12);
  }

  const Waypoints still = resample_by_arc_length({a, a, a}, 4);
  REQUIRE(still.size() == 4);
  for (const Vec3& p : still) CHECK(p == a);
}

TEST_CASE("bezier_smooth of three control points matches the quadratic formula") {
  const Vec3 p0(0.0, 0.0, 1.0);
  const Vec3 p1(2.0, 4.0, -1.0);
  const Vec3 p2(5.0, 1.0, 3.0);
  const std::size_t count = 11;
  const Waypoints curve = bezier_smooth({p0, p1, p2}, count);
  REQUIRE(curve.size() == count);
  for (std::size_t i = 0; i < count; ++i) {
    const double u = sample_u(i, count);
    const Vec3 expected = (1 - u) * (1 - u) * p0 + 2 * u * (1 - u) * p1 + u * u * p2;
    CAPTURE(i);
    check_close(curve[i], expected, 1e-12);
  }
  CHECK(curve.front() == p0);
  CHECK(curve.back() == p2);
}

TEST_CASE("bezier_smooth of 300 collinear points stays finite and on the line") {
  const Vec3 origin(-3.0, 2.0, 7.0);
  const Vec3 direction(1.0, 2.0, -0.5);
  Waypoints control(300);
  for (std::size_t j = 0; j < control.size(); ++j) {
    control[j] = origin + static_cast<double>(j) * direction;
  }
  const Waypoints curve = bezier_smooth(control, 257);
  REQUIRE(curve.size() == 257);
  check_close(curve.front(), control.front(), 1e-12);
  check_close(curve.back(), control.back(), 1e-12);
  for (std::size_t i = 0; i < curve.size(); ++i) {
    CAPTURE(i);
    REQUIRE(curve[i].allFinite());
    CHECK(distance_to_line(curve[i], origin, direction) <= 1e-9);
    // Equally spaced Bezier control points have linear precision: the curve is a + u (n d).
    check_close(curve[i], origin + sample_u(i, curve.size()) * 299.0 * direction, 1e-9);
  }
}

}  // namespace sprout
