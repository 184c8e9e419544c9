// Using sprout's objective from C++: evaluate a path, change a weight, add a cost term of your own
// (with its gradient checked by sprout's gradient checker). Built as build/bin/example_custom_cost_term.
#include <cmath>
#include <iostream>
#include <memory>

#include "sprout/bspline.hpp"
#include "sprout/gradient_check.hpp"
#include "sprout/objective.hpp"
#include "sprout/scenario_io.hpp"

// Climb energy: m g times the metres climbed (descents are free), in kJ for a 2 kg UAV. The
// surrogate rounds max(0, dz) so that its gradient exists at dz = 0.
class ClimbEnergy final : public sprout::CostTerm {
 public:
  std::string name() const override { return "climb_energy"; }
  double value(const sprout::Scenario&, const sprout::Waypoints& p) const override {
    double climb = 0;
    for (std::size_t j = 0; j + 1 < p.size(); ++j) climb += std::max(0.0, p[j + 1].z() - p[j].z());
    return kJoulesPerMetre * climb / 1000.0;
  }
  double surrogate(const sprout::Scenario&, const sprout::Waypoints& p,
                   sprout::Waypoints* grad) const override {
    double climb = 0;
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      const double dz = p[j + 1].z() - p[j].z();
      const double r = std::sqrt(dz * dz + kE * kE);
      climb += 0.5 * (dz + r);  // smooth max(0, dz)
      if (grad) {
        const double d = kJoulesPerMetre / 1000.0 * 0.5 * (1 + dz / r);
        (*grad)[j].z() -= d;
        (*grad)[j + 1].z() += d;
      }
    }
    return kJoulesPerMetre * climb / 1000.0;
  }

 private:
  static constexpr double kJoulesPerMetre = 2.0 * 9.81;
  static constexpr double kE = 0.1;  // m: width of the rounding at dz = 0
};

int main() {
  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  // A detour north of the threats, as a clamped cubic B-spline through 5 control points.
  const sprout::Waypoints controls = {
      scenario->start, {150, 450, 320}, {450, 700, 330}, {700, 800, 280}, scenario->target};
  const sprout::Waypoints path =
      sprout::BSplineBasis(controls.size(), 3, scenario->evaluation.samples).evaluate(controls);

  sprout::Objective objective(scenario);
  const sprout::Evaluation plain = objective.evaluate(path);
  std::cout << "paper weights: feasible " << std::boolalpha << plain.feasible
            << ", Z = " << plain.total << "\n";

  objective.set_weight("length", 2.0);  // b1 = 2: length counts double
  std::cout << "length weighted 2: Z = " << objective.evaluate(path).total << "\n";

  auto climb = std::make_shared<ClimbEnergy>();
  const sprout::GradientCheck check = sprout::check_term_gradient(*climb, *scenario, path);
  std::cout << "climb_energy gradient check: relative error " << check.relative_error << "\n";
  if (check.relative_error > 1e-5) return 1;

  objective.add_term(climb, 10.0);  // 10 cost units per kJ
  const sprout::Evaluation e = objective.evaluate(path);
  std::cout << "with climb_energy: Z = " << e.total
            << "  (climb_energy = " << e.term("climb_energy") << " kJ)\n";
  return 0;
}
