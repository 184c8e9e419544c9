// The analytic gradient of SPSO's surrogate (examples/spso_surrogate.hpp) against central finite
// differences of the same surrogate (finite_difference.hpp, the path sprout takes for a term
// without a gradient), on a zigzag that makes every part of F count: the length, a cylinder's
// danger zone, the nodes' heights over a bumpy ground, and turns and climbs over 45 degrees.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "../examples/spso_term.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/objective/finite_difference.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/scenario/height_field.hpp"

using namespace sprout;

namespace {

// The surrogate with its gradient hidden: what sprout would differentiate by central differences.
class SurrogateWithoutGradient final : public CostTerm {
 public:
  std::string name() const override { return "spso_plain"; }
  double value(const Scenario& s, const Waypoints& p) const override {
    return spso::spso_surrogate(s, p, nullptr);
  }
};

// small_scenario's box (band 0-100 m, so the band's middle is 50 m) with one cylinder at (0, 22)
// of radius 3, a drone of size 1 (its danger distance 10 m), and a ground of 10 m cells whose
// height varies from cell to cell.
Scenario bumpy_scenario() {
  Scenario s = test::small_scenario(nlohmann::json::array({{{"shape", "cylinder"},
                                                            {"center", {0, 22}},
                                                            {"radius", 3},
                                                            {"hard_radius", 4},
                                                            {"danger_radius", 14}}}));
  std::vector<float> heights;
  for (int r = 0; r < 21; ++r) {
    for (int c = 0; c < 21; ++c) {
      heights.push_back(static_cast<float>(5 + 3 * std::sin(0.7 * c) + 2 * std::cos(0.5 * r) +
                                           0.4 * ((r * 7 + c * 13) % 5)));
    }
  }
  s.uav.safe_radius = 1;
  s.terrain = std::make_shared<HeightField>(21, 21, 10.0, -100.0, -100.0, std::move(heights));
  return s;
}

// Start, 10 nodes, target: sharp turns, steep climbs and descents, two segments in the
// cylinder's danger zone; no coordinate on a cell edge of the ground.
Waypoints zigzag(const Scenario& s) {
  return {s.start,
          {-15, 12.3, 58.1},
          {-11.2, -4.7, 71.3},
          {-6.4, 9.9, 44.2},
          {-2.3, 14.1, 47.7},
          {3.7, 17.2, 52.9},
          {7.1, 2.2, 80.4},
          {10.3, -8.8, 49.6},
          {13.6, 6.1, 55.5},
          {16.2, -2.9, 42.8},
          {18.4, 7.7, 51.2},
          s.target};
}

// SPSO's term with its gradient hidden: refinement then differentiates it by central differences.
class SpsoWithoutGradient final : public CostTerm {
 public:
  std::string name() const override { return "spso"; }
  double value(const Scenario& s, const Waypoints& p) const override { return inner_.value(s, p); }
  double surrogate(const Scenario& s, const Waypoints& p, Waypoints*) const override {
    return inner_.surrogate(s, p, nullptr);
  }
  std::size_t defined_waypoints() const override { return inner_.defined_waypoints(); }

 private:
  spso::SpsoCost inner_;
};

// SLSQP on F alone (the built-in terms at weight 0) from the zigzag, with `term`.
RefineResult refine_zigzag(std::shared_ptr<const CostTerm> term) {
  Scenario s = bumpy_scenario();
  s.evaluation.samples = 12;
  s.weights = {0, 0, 0, 0};
  auto scenario = std::make_shared<const Scenario>(s);
  auto objective = std::make_shared<Objective>(scenario);
  objective->add_term(std::move(term), 1.0);
  const Problem problem{objective, SplineSpec{12, 3}};
  Candidate seed;
  seed.control_points = zigzag(s);
  seed.path = BSplineBasis(12, 3, 12).evaluate(seed.control_points);
  seed.evaluation = objective->evaluate(seed.path);
  REQUIRE(seed.evaluation.feasible);
  const RefinerRegistry refiners = builtin_refiner_registry();
  const auto slsqp = refiners.create("nlopt:LD_SLSQP", refiners.default_options("nlopt:LD_SLSQP"));
  RefineBudget budget;
  budget.evaluations = 400;
  return slsqp->refine(problem, {seed}, budget);
}

}  // namespace

TEST_CASE("spso surrogate: every part of F is active on the zigzag") {
  const Scenario s = bumpy_scenario();
  const spso::Parts parts = spso::spso_parts(s, zigzag(s));
  REQUIRE(parts.infinite.empty());
  for (int i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(parts.j[i] > 0);
  }
}

TEST_CASE("spso surrogate: the analytic gradient matches central differences") {
  const Scenario s = bumpy_scenario();
  const Waypoints path = zigzag(s);
  Waypoints analytic(path.size(), Vec3::Zero());
  const double f = spso::spso_surrogate(s, path, &analytic);
  CHECK(f == doctest::Approx(spso::spso_surrogate(s, path, nullptr)));
  const Waypoints numeric =
      difference_gradient(SurrogateWithoutGradient(), s, path, SurrogateOptions{});
  double scale = 0;
  for (const Vec3& g : numeric) scale = std::max(scale, g.norm());
  REQUIRE(scale > 1);
  for (std::size_t i = 0; i < path.size(); ++i) {
    CAPTURE(i);
    CHECK((analytic[i] - numeric[i]).norm() <= 1e-5 * scale);
  }
}

TEST_CASE("spso surrogate: it adds its gradient into the buffer, as the CostTerm contract asks") {
  const Scenario s = bumpy_scenario();
  const Waypoints path = zigzag(s);
  Waypoints once(path.size(), Vec3::Zero());
  spso::spso_surrogate(s, path, &once);
  Waypoints twice = once;
  spso::spso_surrogate(s, path, &twice);
  for (std::size_t i = 0; i < path.size(); ++i) CHECK((twice[i] - 2 * once[i]).norm() < 1e-9);
  CHECK(spso::SpsoCost().has_gradient());
}

TEST_CASE("spso surrogate: equals F where the nearest pixel and the bilinear ground agree") {
  // Nodes on the ground's grid points, clear of the cylinder: there F reads the same ground as
  // the surrogate, and neither has an infinite branch to continue.
  const Scenario s = bumpy_scenario();
  Waypoints path = {s.start};
  for (int k = 1; k <= 10; ++k) {
    path.push_back({-20.0 + 10.0 * (k % 5), -30.0 - 10.0 * (k % 3), 40.0 + 3.0 * k});
  }
  path.push_back(s.target);
  const spso::Parts parts = spso::spso_parts(s, path);
  REQUIRE(parts.infinite.empty());
  CHECK(spso::spso_surrogate(s, path, nullptr) == doctest::Approx(parts.total()).epsilon(1e-12));
}

TEST_CASE("spso term: refinement by its gradient and by finite differences both straighten F") {
  // The same solve twice: with the plugin's analytic gradient, and with it hidden, the way sprout
  // refines a plugin term without one (one central difference per coordinate). Both must be
  // accepted and end close; finite differences stay the path for such plugins.
  const RefineResult analytic = refine_zigzag(std::make_shared<spso::SpsoCost>());
  const RefineResult numeric = refine_zigzag(std::make_shared<SpsoWithoutGradient>());
  REQUIRE(analytic.reports.size() == 1);
  REQUIRE(numeric.reports.size() == 1);
  CHECK(analytic.reports[0].accepted);
  CHECK(numeric.reports[0].accepted);
  const double before = analytic.reports[0].before;
  CHECK(analytic.reports[0].after < 0.9 * before);
  CHECK(numeric.reports[0].after < 0.9 * before);
  CHECK(std::fabs(analytic.reports[0].after - numeric.reports[0].after) <=
        0.02 * analytic.reports[0].after);
}
