// Thinning a path for a ground station: Douglas-Peucker within the tolerance, then legs that
// break the exact safety check get their dropped waypoints back.
#include <doctest/doctest.h>

#include <cmath>

#include "scenario_fixtures.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/mission/path_thinning.hpp"

using namespace sprout;

namespace {

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// From start to target of small_scenario around the sphere at the origin: a half circle of
// 20 in x and 14 in y, in the x-y plane, sampled at n points.
Waypoints detour(std::size_t n) {
  Waypoints path;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = M_PI * static_cast<double>(i) / static_cast<double>(n - 1);
    path.push_back(Vec3(-20 * std::cos(a), 3 + 14 * std::sin(a), 50));
  }
  return path;
}

}  // namespace

TEST_CASE("thinning: a straight line keeps its two ends, every dropped point is within tolerance") {
  const Scenario s = test::small_scenario();
  const ThinnedPath straight = thin_path(s, straight_path(s, 50), 0.5);
  CHECK(straight.points.size() == 2);
  CHECK(straight.safety.feasible);

  const Waypoints path = detour(200);
  for (double tolerance : {0.01, 0.5, 2.0}) {
    const ThinnedPath t = thin_path(s, path, tolerance);
    CAPTURE(tolerance);
    REQUIRE(t.points.size() >= 2);
    CHECK(t.points.size() < path.size());
    CHECK(t.points.front() == path.front());
    CHECK(t.points.back() == path.back());
    CHECK(t.restored == 0);
    CHECK(t.safety.feasible);
    for (std::size_t k = 0; k + 1 < t.kept.size(); ++k) {
      for (std::size_t i = t.kept[k] + 1; i < t.kept[k + 1]; ++i) {
        CHECK(distance_to_segment(path[i], path[t.kept[k]], path[t.kept[k + 1]]) <=
              tolerance + 1e-9);
      }
    }
  }
  // A looser tolerance never keeps more points.
  CHECK(thin_path(s, path, 2.0).points.size() <= thin_path(s, path, 0.5).points.size());
}

TEST_CASE("thinning: a leg that would cut through a hard radius gets its points back") {
  // A sphere at the origin whose hard radius (8 m) the straight line (3 m away) would cut.
  const Scenario s = test::small_scenario(nlohmann::json::array(
      {{{"center", {0, 0, 50}}, {"radius", 8}, {"hard_radius", 8}, {"danger_radius", 12}}}));
  REQUIRE_FALSE(assess_safety(s, straight_path(s, 50)).feasible);
  const Waypoints path = detour(120);
  REQUIRE(assess_safety(s, path).feasible);
  // A tolerance wider than the detour would fly the straight line through the sphere.
  const ThinnedPath t = thin_path(s, path, 100.0);
  CHECK(t.restored > 0);
  CHECK(t.safety.feasible);
  CHECK(t.points.size() > 2);
  for (std::size_t k = 0; k < t.kept.size(); ++k) CHECK(t.points[k] == path[t.kept[k]]);
}

TEST_CASE("thinning: bad tolerances and short paths are refused") {
  const Scenario s = test::small_scenario();
  CHECK_THROWS_AS(thin_path(s, straight_path(s, 5), -1), InputError);
  CHECK_THROWS_AS(thin_path(s, straight_path(s, 5), std::nan("")), InputError);
  CHECK_THROWS_AS(thin_path(s, {s.start}, 1), InputError);
}
