#include "nlopt/nlopt_problem.hpp"

#include <algorithm>

namespace sprout::nlopt_detail {

namespace {
constexpr double kInset = 1e-6;  // m
}  // namespace

NloptBounds nlopt_bounds(const FlatObjective& flat) {
  NloptBounds b{flat.lower_bounds(), flat.upper_bounds(), false};
  const Scenario& s = flat.objective().scenario();
  b.band_in_bounds = s.altitude.reference == AltitudeReference::absolute;
  for (std::size_t i = 0; i < b.lower.size(); ++i) {
    if (b.band_in_bounds && i % 3 == 2) {
      b.lower[i] = std::max(b.lower[i], s.altitude.min);
      b.upper[i] = std::min(b.upper[i], s.altitude.max);
    }
    if (b.upper[i] - b.lower[i] > 2 * kInset) {
      b.lower[i] += kInset;
      b.upper[i] -= kInset;
    }
  }
  return b;
}

std::vector<std::size_t> nlopt_constraint_rows(const PathConstraints& constraints,
                                               const NloptBounds& bounds) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < constraints.size(); ++r) {
    const ConstraintKind kind = constraints.info()[r].kind;
    const bool altitude =
        kind == ConstraintKind::altitude_min || kind == ConstraintKind::altitude_max;
    if (!(altitude && bounds.band_in_bounds)) rows.push_back(r);
  }
  return rows;
}

}  // namespace sprout::nlopt_detail
