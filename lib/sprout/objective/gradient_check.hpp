#pragma once
// A gradient checker: compares an analytic gradient with central finite differences, for tests
// of sprout's own terms and for users who write terms of their own.
#include <functional>
#include <vector>

#include "sprout/objective/cost_term.hpp"

namespace sprout {

struct GradientCheck {
  double max_abs_error = 0;   // largest |analytic - numeric| over the components
  double relative_error = 0;  // ||analytic - numeric|| / max(||numeric||, ||analytic||, floor)
  std::size_t worst_index = 0;
  std::vector<double> analytic, numeric;
};

// f(x, grad) returns the value and, when grad is not null, writes the gradient. The step for
// component i is step * max(1, |x_i|). `floor` keeps the relative error meaningful for a zero
// gradient.
GradientCheck check_gradient(const std::function<double(const double*, double*)>& f,
                             const std::vector<double>& x, double step = 1e-6, double floor = 1e-8);

// The same for a cost term's surrogate with respect to the interior waypoints of a path (the first
// and last waypoints stay fixed, as in planning).
GradientCheck check_term_gradient(const CostTerm& term, const Scenario& scenario,
                                  const Waypoints& path, double step = 1e-6);

}  // namespace sprout
