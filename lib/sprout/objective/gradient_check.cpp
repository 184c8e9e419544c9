#include "sprout/objective/gradient_check.hpp"

#include <algorithm>
#include <cmath>

namespace sprout {

GradientCheck check_gradient(const std::function<double(const double*, double*)>& f,
                             const std::vector<double>& x, double step, double floor) {
  GradientCheck r;
  const std::size_t n = x.size();
  r.analytic.assign(n, 0.0);
  r.numeric.assign(n, 0.0);
  f(x.data(), r.analytic.data());
  std::vector<double> probe = x;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = step * std::max(1.0, std::fabs(x[i]));
    probe[i] = x[i] + h;
    const double up = f(probe.data(), nullptr);
    probe[i] = x[i] - h;
    const double down = f(probe.data(), nullptr);
    probe[i] = x[i];
    r.numeric[i] = (up - down) / (2 * h);
  }
  double diff2 = 0, num2 = 0, ana2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::fabs(r.analytic[i] - r.numeric[i]);
    if (d > r.max_abs_error) {
      r.max_abs_error = d;
      r.worst_index = i;
    }
    diff2 += d * d;
    num2 += r.numeric[i] * r.numeric[i];
    ana2 += r.analytic[i] * r.analytic[i];
  }
  r.relative_error = std::sqrt(diff2) / std::max({std::sqrt(num2), std::sqrt(ana2), floor});
  return r;
}

GradientCheck check_term_gradient(const CostTerm& term, const Scenario& scenario,
                                  const Waypoints& path, double step) {
  const std::size_t interior = path.size() >= 2 ? path.size() - 2 : 0;
  std::vector<double> x(3 * interior);
  for (std::size_t i = 0; i < interior; ++i) {
    for (int a = 0; a < 3; ++a) x[3 * i + static_cast<std::size_t>(a)] = path[i + 1][a];
  }
  auto f = [&](const double* v, double* grad) {
    Waypoints p = path;
    for (std::size_t i = 0; i < interior; ++i)
      p[i + 1] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    if (!grad) return term.surrogate(scenario, p, nullptr);
    Waypoints g(p.size(), Vec3::Zero());
    const double value = term.surrogate(scenario, p, &g);
    for (std::size_t i = 0; i < interior; ++i) {
      for (int a = 0; a < 3; ++a) grad[3 * i + static_cast<std::size_t>(a)] = g[i + 1][a];
    }
    return value;
  };
  return check_gradient(f, x, step);
}

}  // namespace sprout
