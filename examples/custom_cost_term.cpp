// Extending the objective: a cost term of your own (a soft preference for a cruise altitude), its
// gradient checked with sprout's gradient checker, added to the objective with a weight, and
// used by the planning pipeline with refinement. Built as build/bin/example_custom_cost_term; the
// test suite runs it, and it exits 1 when a check fails.
#include <cmath>
#include <cstdio>
#include <memory>

#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/cost_term.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/gradient_check.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

// A soft altitude preference: the mean over the waypoints of ((z - cruise) / 10 m)^2. It is smooth
// already, so its surrogate is its value; the surrogate ADDS its gradient into grad, as every
// term must. (A term with kinks rounds them in the surrogate: see climb_energy.hpp.)
class CruiseAltitude final : public sprout::CostTerm {
 public:
  explicit CruiseAltitude(double cruise) : cruise_(cruise) {}
  std::string name() const override { return "cruise_altitude"; }
  bool has_gradient() const override { return true; }
  std::string description() const override {
    return "mean squared distance from the cruise altitude, in units of 10 m";
  }
  double value(const sprout::Scenario& s, const sprout::Waypoints& p) const override {
    return surrogate(s, p, nullptr);
  }
  double surrogate(const sprout::Scenario&, const sprout::Waypoints& p,
                   sprout::Waypoints* grad) const override {
    const double n = static_cast<double>(p.size());
    double sum = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = (p[i].z() - cruise_) / kScale;
      sum += d * d;
      if (grad) (*grad)[i].z() += 2 * d / kScale / n;
    }
    return sum / n;
  }

 private:
  static constexpr double kScale = 10;  // m
  double cruise_;
};

namespace {

constexpr double kCruise = 330;  // m

// Mean |z - cruise| of a path, m: what the preference is about.
double mean_deviation(const sprout::Waypoints& p) {
  double sum = 0;
  for (const auto& w : p) sum += std::fabs(w.z() - kCruise);
  return sum / static_cast<double>(p.size());
}

// MSPGPP, then NLopt's SLSQP, through plan_path: the pipeline `sprout plan` runs.
sprout::PlanResult plan(std::shared_ptr<const sprout::Objective> objective) {
  const sprout::SeederRegistry seeders = sprout::builtin_seeder_registry();
  const sprout::RefinerRegistry refiners = sprout::builtin_refiner_registry();
  const auto seeder = seeders.create("mspgpp", seeders.default_options("mspgpp"));
  const auto refiner =
      refiners.create("nlopt:LD_SLSQP", refiners.default_options("nlopt:LD_SLSQP"));
  sprout::PlanRequest request;
  request.seeding = {/*seed=*/1, sprout::Budget{100, 0, 0}, /*candidates=*/3};
  const sprout::Problem problem{std::move(objective), sprout::SplineSpec{12, 3}};
  return sprout::plan_path(problem, *seeder, refiner.get(), request);
}

}  // namespace

int main() {
  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  auto cruise = std::make_shared<CruiseAltitude>(kCruise);

  // 1. The term's gradient against central finite differences, on a detour north of the threats
  //    (a clamped cubic B-spline through 5 control points).
  const sprout::Waypoints controls = {
      scenario->start, {150, 450, 320}, {450, 700, 330}, {700, 800, 280}, scenario->target};
  const sprout::Waypoints path =
      sprout::BSplineBasis(controls.size(), 3, scenario->evaluation.samples).evaluate(controls);
  const sprout::GradientCheck term_check = sprout::check_term_gradient(*cruise, *scenario, path);
  std::printf("cruise_altitude gradient check: relative error %.2e\n", term_check.relative_error);
  if (term_check.relative_error > 1e-6) return 1;

  // 2. Added to the objective with weight 10.
  auto objective = std::make_shared<sprout::Objective>(scenario);
  objective->add_term(cruise, 10.0);
  const sprout::Evaluation e = objective->evaluate(path);
  std::printf("detour with cruise_altitude: Z = %.2f (cruise_altitude = %.3f, weight %g)\n",
              e.total, e.term("cruise_altitude"), objective->weight("cruise_altitude"));

  // The whole objective as f(x, grad), the form refiners see, checked the same way.
  const sprout::FlatObjective flat(objective, controls.size(), 3);
  const sprout::GradientCheck flat_check = sprout::check_gradient(
      [&](const double* x, double* g) { return flat(x, g); }, flat.to_vector(controls));
  std::printf("objective gradient check: relative error %.2e\n", flat_check.relative_error);
  if (flat_check.relative_error > 1e-5) return 1;

  // 3. Planned with and without the term: the same seed, the same pipeline.
  const sprout::PlanResult without = plan(std::make_shared<sprout::Objective>(scenario));
  const sprout::PlanResult with = plan(objective);
  if (!without.found() || !with.found()) return 1;
  const sprout::Candidate& plain = without.candidates.front();
  const sprout::Candidate& cruising = with.candidates.front();
  std::printf(
      "plan without cruise_altitude: Z = %.2f, length %.1f m, %.1f m from %g m on average\n",
      plain.evaluation.total, plain.evaluation.term("length"), mean_deviation(plain.path), kCruise);
  std::printf(
      "plan with cruise_altitude:    Z = %.2f, length %.1f m, %.1f m from %g m on average\n",
      cruising.evaluation.total, cruising.evaluation.term("length"), mean_deviation(cruising.path),
      kCruise);
  if (!cruising.evaluation.feasible || !with.refinement) return 1;
  if (mean_deviation(cruising.path) >= mean_deviation(plain.path)) return 1;
  std::printf("OK: with the term the plan keeps closer to the cruise altitude\n");
  return 0;
}
