// Your own weights: load a scenario, evaluate a path and print its breakdown, then change the
// weights in code and watch the ranking of two paths flip. Built as
// build/bin/example_evaluate_path [SCENARIO] (a file or a built-in name; default paper); the test
// suite runs it, and it exits 1 when the ranking does not flip.
#include <cstdio>
#include <memory>
#include <string>

#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/path/bspline.hpp"

namespace {

// Z = sum of b_i Z_i (eq. 12), one term a line, and the safety margins.
void print_breakdown(const char* label, const sprout::Evaluation& e) {
  std::printf("%s: %s, Z = %.2f\n", label, e.feasible ? "feasible" : "NOT feasible", e.total);
  for (const auto& t : e.terms) {
    std::printf("  %-9s b = %-5g Z_i = %10.3f   b * Z_i = %10.3f\n", t.name.c_str(), t.weight,
                t.value, t.weight * t.value);
  }
  std::printf("  closest threat %.1f m, lowest terrain clearance %.1f m\n",
              e.safety.min_threat_clearance, e.safety.min_terrain_clearance);
}

// A path as a clamped cubic B-spline through the start, three control points and the target.
sprout::Waypoints spline_path(const sprout::Scenario& s, const sprout::Waypoints& middle) {
  sprout::Waypoints controls{s.start};
  controls.insert(controls.end(), middle.begin(), middle.end());
  controls.push_back(s.target);
  return sprout::BSplineBasis(controls.size(), 3, s.evaluation.samples).evaluate(controls);
}

const char* first(const sprout::Objective& objective, const sprout::Waypoints& a,
                  const sprout::Waypoints& b) {
  return objective.total(a) <= objective.total(b) ? "the path over the threats"
                                                  : "the detour around them";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "paper";
  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario(name));
  sprout::Objective objective(scenario);  // Z1..Z4 with the scenario's weights b1..b4

  // Two ways from the start to the target: straight on but climbing over the threats, through
  // their danger zones; and a longer detour north of them at cruise height.
  const sprout::Waypoints over =
      spline_path(*scenario, {{280, 260, 395}, {475, 425, 395}, {670, 590, 390}});
  const sprout::Waypoints around =
      spline_path(*scenario, {{150, 450, 320}, {450, 700, 330}, {700, 800, 280}});

  std::printf("scenario '%s', %zu waypoints a path\n", scenario->name.c_str(), over.size());
  print_breakdown("over the threats", objective.evaluate(over));
  print_breakdown("around them", objective.evaluate(around));
  const std::string before = first(objective, over, around);
  std::printf("paper weights: %s ranks first\n", before.c_str());

  // A user for whom distance flown counts three times and exposure hardly at all: b1 = 3 and
  // b3 = 0.01.
  objective.set_weight("length", 3.0);
  objective.set_weight("threat", 0.01);
  std::printf("with b1 = 3 (length) and b3 = 0.01 (threat): Z over = %.2f, Z around = %.2f\n",
              objective.total(over), objective.total(around));
  const std::string after = first(objective, over, around);
  std::printf("new weights: %s ranks first\n", after.c_str());
  if (after == before) return 1;
  std::printf("OK: the ranking flips\n");
  return 0;
}
