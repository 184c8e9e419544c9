#include "sprout/objective/finite_difference.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/base/parallel_for.hpp"

namespace sprout {

Waypoints difference_gradient(const CostTerm& term, const Scenario& scenario, const Waypoints& path,
                              const SurrogateOptions& options) {
  Waypoints grad(path.size(), Vec3::Zero());
  // One task per waypoint, each on its own copy of the path: a task writes only its own slot,
  // so the result is the same on any number of threads.
  parallel_for(path.size(), options.difference_threads, [&](std::size_t i) {
    Waypoints probe = path;
    for (int a = 0; a < 3; ++a) {
      const double x = path[i][a];
      const double h = options.difference_step * std::max(1.0, std::fabs(x));
      probe[i][a] = x + h;
      const double up = term.surrogate(scenario, probe, nullptr);
      probe[i][a] = x - h;
      const double down = term.surrogate(scenario, probe, nullptr);
      probe[i][a] = x;
      const double slope = (up - down) / (2 * h);
      grad[i][a] = std::isfinite(slope) ? slope : 0.0;
    }
  });
  return grad;
}

double term_surrogate(const CostTerm& term, const Scenario& scenario, const Waypoints& path,
                      Waypoints* grad, const SurrogateOptions& options) {
  if (term.has_gradient()) return term.surrogate(scenario, path, grad);
  const double value = term.surrogate(scenario, path, nullptr);
  if (grad) {
    const Waypoints g = difference_gradient(term, scenario, path, options);
    for (std::size_t i = 0; i < path.size(); ++i) (*grad)[i] += g[i];
  }
  return value;
}

}  // namespace sprout
