#pragma once
// A cost term of the user's own: climb energy, m g times the metres climbed (descents are free),
// in kJ for a 2 kg UAV. The plugin (example_plugin.cpp) registers it.
#include <algorithm>
#include <cmath>

#include "sprout/objective/cost_term.hpp"

class ClimbEnergy final : public sprout::CostTerm {
 public:
  std::string name() const override { return "climb_energy"; }
  bool has_gradient() const override { return true; }
  std::string description() const override {
    return "energy to climb, kJ for a 2 kg UAV (descents are free)";
  }
  double value(const sprout::Scenario&, const sprout::Waypoints& p) const override {
    double climb = 0;
    for (std::size_t j = 0; j + 1 < p.size(); ++j) climb += std::max(0.0, p[j + 1].z() - p[j].z());
    return kJoulesPerMetre * climb / 1000.0;
  }
  // pagmo's seeders need a bound over feasible paths (docs/pagmo.md): no segment of a path inside
  // the box climbs more than the box is high.
  std::optional<double> feasible_bound(const sprout::Scenario& s) const override {
    const double segments = static_cast<double>(s.evaluation.samples) - 1.0;
    return kJoulesPerMetre * segments * (s.bounds.max.z() - s.bounds.min.z()) / 1000.0;
  }
  // max(0, dz) has no gradient at dz = 0; the surrogate rounds it to (dz + sqrt(dz^2 + e^2)) / 2
  // and ADDS its gradient into grad, as every term must.
  double surrogate(const sprout::Scenario&, const sprout::Waypoints& p,
                   sprout::Waypoints* grad) const override {
    double climb = 0;
    for (std::size_t j = 0; j + 1 < p.size(); ++j) {
      const double dz = p[j + 1].z() - p[j].z();
      const double r = std::sqrt(dz * dz + kE * kE);
      climb += 0.5 * (dz + r);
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
