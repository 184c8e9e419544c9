// The smooth surrogate agrees with the exact Z on feasible paths (the spec: within 1 %; here to
// five times the measured gap), and is exact where the model has no kink.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "path_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/objective/standard_terms.hpp"

using namespace sprout;

namespace {

// The spec promises the surrogate within 1 % of Z on feasible paths (docs/cost-model.md); these
// paths keep much closer. Measured on them (2026-12-17): Z within 5.2e-5 (the worst of 39 paths,
// which the first test logs), Z3 within 1.4e-4 (seeds 2, 5, 9: 1.4e-4, 1.2e-4, 1.3e-4). Each
// tolerance is 5 times that, so a change that loosens the surrogate tenfold fails here long
// before it breaks the spec's 1 %.
constexpr double kSurrogateTolerance = 2.5e-4;
constexpr double kThreatSurrogateTolerance = 7e-4;

}  // namespace

TEST_CASE("surrogate: within 1 % of the exact Z on feasible paths of the paper scenario") {
  const auto s = test::paper();
  const Objective objective(s);
  int feasible = 0;
  double worst = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const Waypoints path = test::paper_route(*s, 25.0, seed);
    const Evaluation e = objective.evaluate(path);
    if (!e.feasible) continue;
    ++feasible;
    const double z = objective.surrogate(path, nullptr);
    worst = std::max(worst, std::fabs(z - e.total) / e.total);
    CAPTURE(seed);
    CHECK(z == doctest::Approx(e.total).epsilon(kSurrogateTolerance));
    CHECK(feasibility_penalty(*s, path, nullptr) == 0.0);
  }
  MESSAGE("worst relative gap over " << feasible << " feasible paths: " << worst);
  CHECK(feasible >= 10);
}

TEST_CASE("surrogate: Z1 is exact, Z2 and Z4 within their smoothing widths") {
  const auto s = test::paper();
  const Waypoints path = test::paper_route(*s, 20.0, 3);
  const SurrogateOptions o;
  CHECK(LengthTerm().surrogate(*s, path, nullptr) == doctest::Approx(LengthTerm().value(*s, path)));
  // Each |dz| loses at most abs_smoothing, each angle at most angle_smoothing.
  const double segments = static_cast<double>(path.size() - 1);
  const double z2 = AltitudeTerm().value(*s, path),
               z2s = AltitudeTerm(o).surrogate(*s, path, nullptr);
  CHECK(z2 - z2s >= 0);
  CHECK(z2 - z2s <= s->altitude.cost_per_meter * o.abs_smoothing * segments);
  const double z4 = ManeuverTerm().value(*s, path),
               z4s = ManeuverTerm(o).surrogate(*s, path, nullptr);
  const double per_angle =
      std::max(s->maneuver.yaw_coeff, s->maneuver.pitch_coeff) /
      (std::min(s->uav.max_yaw_deg, s->uav.max_pitch_deg) * std::numbers::pi / 180.0);
  CHECK(std::fabs(z4 - z4s) <= per_angle * o.angle_smoothing * 2 * segments);
}

TEST_CASE("surrogate: Z3 agrees with the exact threat term (within 1 %, here 7e-4)") {
  const auto s = test::paper();
  for (unsigned seed : {2u, 5u, 9u}) {
    const Waypoints path = test::paper_route(*s, 15.0, seed);
    const double exact = ThreatTerm().value(*s, path);
    REQUIRE(exact > 0);
    CAPTURE(seed);
    CHECK(ThreatTerm().surrogate(*s, path, nullptr) ==
          doctest::Approx(exact).epsilon(kThreatSurrogateTolerance));
  }
}

TEST_CASE("surrogate: infeasible paths pay a penalty that grows with the violation") {
  const auto s = test::paper();
  const Objective objective(s);
  Waypoints path = test::paper_route(*s, 0, 1);
  const double clear = objective.surrogate(path, nullptr);
  const ThreatZone& zone = s->zones[0];
  // Pull one waypoint toward threat 0's centre, deeper and deeper.
  const std::size_t i = 40;
  double previous = clear;
  for (double depth : {5.0, 10.0, 20.0}) {
    Waypoints p = path;
    const Vec3 toward = (zone.center - p[i]).normalized();
    const double gap = (zone.center - p[i]).norm() - zone.radii.hard;
    p[i] += (gap + depth) * toward;
    REQUIRE_FALSE(objective.evaluate(p).feasible);
    const double z = objective.surrogate(p, nullptr);
    CHECK(z > previous);
    previous = z;
  }
}
