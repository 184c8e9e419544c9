// Z1..Z4 against values worked by hand on small paths (cost-model §4), to the spec's 1e-9.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "scenario_fixtures.hpp"
#include "spec_tolerance.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "sprout/path/path_angles.hpp"

using namespace sprout;
using sprout::test::one_sphere;
using sprout::test::small_scenario;
using sprout::test::spec_exact;

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

TEST_CASE("terms: Z1 is the polyline length, Z2 h_k times climb plus descent") {
  const Scenario s = small_scenario();
  // Legs: (3,4,0) -> 5 m; (0,0,-2) -> 2 m; (6,0,8) -> 10 m. Climb/descent 0 + 2 + 8 = 10 m.
  const Waypoints path = {{-20, 3, 50}, {-17, 7, 50}, {-17, 7, 48}, {-11, 7, 56}};
  CHECK(LengthTerm().value(s, path) == spec_exact(17.0));
  CHECK(AltitudeTerm().value(s, path) == spec_exact(0.5 * 10.0));
}

TEST_CASE("terms: Z4 prices a right-angle turn and a 45 degree climb") {
  const Scenario s = small_scenario();
  // A level leg east, a level leg north (yaw 90 deg), then a leg climbing 10 m over 10 m (45 deg).
  const Waypoints path = {{0, 0, 50}, {10, 0, 50}, {10, 10, 50}, {10, 20, 60}};
  // yaw: 90 deg at waypoint 1, 0 at waypoint 2; pitch: 0, 0, 45 deg.
  const double expected = 0.6 * (kPi / 2) / (kPi / 4) + 0.4 * (kPi / 4) / (kPi / 4);
  CHECK(ManeuverTerm().value(s, path) == spec_exact(expected));
  CHECK(yaw_angle(path, 1) == spec_exact(kPi / 2));
  CHECK(pitch_angle(path, 2) == spec_exact(kPi / 4));
}

TEST_CASE("terms: Z4 pitch uses the Euclidean horizontal length, yaw is 0 on a vertical leg") {
  const Waypoints path = {{0, 0, 0}, {3, 4, 5}, {3, 4, 9}, {6, 8, 9}};
  // Horizontal length 5 (not |3| + |4| = 7), so the first leg climbs at exactly 45 degrees.
  CHECK(pitch_angle(path, 0) == spec_exact(kPi / 4));
  CHECK(pitch_angle(path, 1) == spec_exact(kPi / 2));
  CHECK(yaw_angle(path, 1) == 0.0);  // the leg into waypoint 2 has no horizontal length
  CHECK(yaw_angle(path, 2) == 0.0);
}

TEST_CASE("terms: Z3 on a straight pass beside a sphere, summed node by node") {
  // The path runs along y = 3, z = 50 from x = -20 to 20; the threat at the origin of that plane
  // has L = 10. Nodes every metre at x = -20..20; in the zone where x^2 + 9 < 100, i.e. |x| <= 9.
  const Scenario s = small_scenario(one_sphere());
  const Waypoints path = {{-20, 3, 50}, {20, 3, 50}};
  double c_d = 0;
  for (int x = -9; x <= 9; ++x) c_d += 10.0 - std::sqrt(x * x + 9.0);  // interior weights 1
  const double c_t = 18.0 / 20.0;  // |d_last - d_first| = 18 m at 20 m/s
  CHECK(ThreatTerm().value(s, path) == spec_exact(c_t + c_d));

  SUBCASE("splitting the segment at a node changes nothing (halved end weights)") {
    const Waypoints split = {{-20, 3, 50}, {0, 3, 50}, {20, 3, 50}};
    CHECK(ThreatTerm().value(s, split) == spec_exact(c_t + c_d));
  }
  SUBCASE("a cylinder covering the path's height measures the same horizontal distance") {
    const Scenario c = small_scenario(nlohmann::json::array({{{"shape", "cylinder"},
                                                              {"center", {0, 0}},
                                                              {"radius", 1},
                                                              {"hard_radius", 1},
                                                              {"danger_radius", 10},
                                                              {"z_min", 0},
                                                              {"z_max", 60}}}));
    CHECK(ThreatTerm().value(c, path) == spec_exact(c_t + c_d));
  }
  SUBCASE("a cylinder below the path costs nothing") {
    const Scenario c = small_scenario(nlohmann::json::array({{{"shape", "cylinder"},
                                                              {"center", {0, 0}},
                                                              {"radius", 1},
                                                              {"hard_radius", 1},
                                                              {"danger_radius", 10},
                                                              {"z_max", 40}}}));
    CHECK(ThreatTerm().value(c, path) == 0.0);
  }
}

TEST_CASE("terms: Z3's C_d is an integral, nearly independent of threat_step") {
  // The integral of 10 - sqrt(x^2 + 9) over |x| < sqrt(91), in closed form.
  const double a = std::sqrt(91.0);
  const double integral = 2 * (10 * a - 0.5 * (a * 10 + 9 * std::asinh(a / 3)));
  const Waypoints path = {{-20, 3, 50}, {20, 3, 50}};
  for (double step : {1.0, 0.5, 0.1}) {
    const Scenario s = small_scenario(one_sphere(), step);
    const double z3 = ThreatTerm().value(s, path);
    // C_t is the in-zone chord (2 sqrt(91) m) at 20 m/s, up to one node spacing.
    const double c_t = 2 * a / 20.0;
    // Measured gaps (node sums against the closed form): 3.1e-4, 3.4e-4 and 4.1e-5 at steps 1,
    // 0.5 and 0.1 m. The tolerance is 5 times the worst.
    CHECK(z3 - c_t == doctest::Approx(integral).epsilon(1.7e-3));
  }
}

TEST_CASE("terms: Z3 is zero outside every danger zone") {
  const Scenario s = small_scenario(one_sphere());
  const Waypoints path = {{-20, 3, 50}, {-20, 30, 50}, {20, 30, 50}, {20, 3, 50}};
  CHECK(ThreatTerm().value(s, path) == 0.0);
}

TEST_CASE("terms: Z is the weighted sum, and weights are the scenario's") {
  auto s = std::make_shared<Scenario>(small_scenario(one_sphere()));
  s->weights = {2.0, 3.0, 0.5, 7.0};
  Objective objective(s);
  const Waypoints path = {{-20, 3, 50}, {-5, 20, 60}, {20, 3, 50}};
  const Evaluation e = objective.evaluate(path);
  REQUIRE(e.feasible);
  const double expected = 2.0 * LengthTerm().value(*s, path) +
                          3.0 * AltitudeTerm().value(*s, path) +
                          0.5 * ThreatTerm().value(*s, path) + 7.0 * ManeuverTerm().value(*s, path);
  CHECK(e.total == spec_exact(expected));
  CHECK(objective.total(path) == spec_exact(expected));
  objective.set_weight("threat", 0.0);
  CHECK(objective.evaluate(path).total ==
        spec_exact(expected - 0.5 * ThreatTerm().value(*s, path)));
  CHECK_THROWS(objective.set_weight("nonesuch", 1.0));
  CHECK_THROWS(objective.set_weight("length", -1.0));
}
