#pragma once
// The cost-term battery's gradient check as a verdict: empty when a term's surrogate gradient
// agrees with central finite differences, else by how much it does not. test_gradients.cpp
// applies it to every standard term; test_term_verdicts.cpp shows that it rejects a term whose
// gradient is off by a small factor.
#include <sstream>
#include <string>

#include "sprout/objective/gradient_check.hpp"

namespace sprout::test {

// Central differences at a step of 1e-7 (times max(1, |x|)). Measured on two paper routes
// (test_term_verdicts.cpp logs it), the worst relative gap is 5.9e-6, Z4's, then 1.9e-6, Z2's: the
// truncation error of their smoothed kinks (|dz| and angles rounded over 0.01 m and 0.01 rad),
// which falls 100-fold per tenfold smaller step, while Z1's and Z3's rounding error (2e-7, 3e-9)
// grows at smaller steps. The tolerance is 5 times the worst measured gap, and 30 times smaller
// than the 1e-3 of a gradient 0.1 % off.
constexpr double kTermGradientTolerance = 3e-5;
constexpr double kTermGradientStep = 1e-7;

inline std::string term_gradient_verdict(const CostTerm& term, const Scenario& scenario,
                                         const Waypoints& path) {
  const GradientCheck r = check_term_gradient(term, scenario, path, kTermGradientStep);
  if (r.relative_error <= kTermGradientTolerance) return {};
  std::ostringstream why;
  why << term.name() << ": gradient off by " << r.relative_error << " (relative), worst at "
      << r.worst_index;
  return why.str();
}

}  // namespace sprout::test
