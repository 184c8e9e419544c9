// Z1, paper eq. 3.
#include "sprout/objective/standard_terms.hpp"

namespace sprout {

double LengthTerm::value(const Scenario&, const Waypoints& path) const {
  double total = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) total += (path[j + 1] - path[j]).norm();
  return total;
}

// The length is already smooth wherever a segment has length; a zero-length segment contributes
// a zero (sub)gradient.
double LengthTerm::surrogate(const Scenario&, const Waypoints& path, Waypoints* grad) const {
  double total = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    Vec3 d = path[j + 1] - path[j];
    double s = d.norm();
    total += s;
    if (grad && s > 0) {
      Vec3 u = d / s;
      (*grad)[j] -= u;
      (*grad)[j + 1] += u;
    }
  }
  return total;
}

}  // namespace sprout
