#include "sprout/pagmo/term_bounds.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sprout/base/constants.hpp"
#include "sprout/base/input_error.hpp"

namespace sprout::pagmo_adapter {
namespace {

double bound_of(const std::string& term, const Scenario& s) {
  const double segments = static_cast<double>(s.evaluation.samples) - 1.0;
  const double length_max = segments * (s.bounds.max - s.bounds.min).norm();
  if (term == "length") return length_max;
  if (term == "altitude") {
    return s.altitude.cost_per_meter * segments * (s.bounds.max.z() - s.bounds.min.z());
  }
  if (term == "threat") {
    double per_metre = 0;
    for (const auto& z : s.zones) per_metre += 1.0 / s.uav.speed + z.radii.danger;
    return length_max * per_metre;
  }
  if (term == "maneuver") {
    const double yaw =
        s.maneuver.yaw_coeff * std::numbers::pi / (s.uav.max_yaw_deg * kRadiansPerDegree);
    const double pitch =
        s.maneuver.pitch_coeff * (std::numbers::pi / 2) / (s.uav.max_pitch_deg * kRadiansPerDegree);
    return (segments - 1.0) * yaw + segments * pitch;
  }
  // The penalty form ranks every feasible path below every infeasible one through this bound
  // (docs/pagmo.md); a user's term has no known range, so the request cannot be met.
  throw InputError("--seeder", "pagmo seeders need a bound on every cost term, and the term '" +
                                   term +
                                   "' has none; give ProblemOptions::term_bounds in C++, "
                                   "or use one of sprout's own seeders");
}

}  // namespace

std::vector<double> feasible_term_bounds(const Objective& objective,
                                         const std::vector<double>& given) {
  const auto& terms = objective.terms();
  if (!given.empty()) {
    if (given.size() != terms.size()) {
      throw std::invalid_argument("pagmo problem: term_bounds needs one bound per cost term");
    }
    for (double b : given) {
      if (!std::isfinite(b) || b < 0) {
        throw std::invalid_argument("pagmo problem: term bounds must be finite and >= 0");
      }
    }
    return given;
  }
  std::vector<double> bounds;
  for (const auto& t : terms) bounds.push_back(bound_of(t.term->name(), objective.scenario()));
  return bounds;
}

double feasible_total_bound(const Objective& objective, const std::vector<double>& term_bounds) {
  double total = 0;
  for (std::size_t i = 0; i < term_bounds.size(); ++i) {
    total += objective.terms()[i].weight * term_bounds[i];
  }
  return total;
}

}  // namespace sprout::pagmo_adapter
