// Z2, paper eqs. 4-5: H_ij = h_k |z_{j+1} - z_j|, summed over segments.
#include <cmath>

#include "sprout/base/smooth.hpp"
#include "sprout/objective/standard_terms.hpp"

namespace sprout {

double AltitudeTerm::value(const Scenario& s, const Waypoints& path) const {
  double climb = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j)
    climb += std::fabs(path[j + 1].z() - path[j].z());
  return s.altitude.cost_per_meter * climb;
}

double AltitudeTerm::surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const {
  const double hk = s.altitude.cost_per_meter;
  double climb = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    double d = 0;
    climb += smooth::abs(path[j + 1].z() - path[j].z(), options_.abs_smoothing, d);
    if (grad) {
      (*grad)[j].z() -= hk * d;
      (*grad)[j + 1].z() += hk * d;
    }
  }
  return hk * climb;
}

}  // namespace sprout
