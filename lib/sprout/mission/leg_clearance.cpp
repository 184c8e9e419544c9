#include "sprout/mission/leg_clearance.hpp"

#include <algorithm>
#include <cmath>

namespace sprout {

double leg_clearance_step(const Scenario& scenario) {
  constexpr double kAtMostOneMetre = 1.0;
  return scenario.terrain ? std::min(kAtMostOneMetre, scenario.terrain->cell_size())
                          : kAtMostOneMetre;
}

std::vector<LegClearance> leg_clearances(const Scenario& scenario, const Waypoints& points) {
  const double step = leg_clearance_step(scenario);
  std::vector<LegClearance> legs;
  legs.reserve(points.size() > 0 ? points.size() - 1 : 0);
  for (std::size_t j = 0; j + 1 < points.size(); ++j) {
    const Vec3 &a = points[j], &b = points[j + 1];
    // Intervals of at most `step` along the whole 3-D leg: never coarser over the ground either.
    const auto intervals =
        static_cast<std::size_t>(std::max(1.0, std::ceil((b - a).norm() / step)));
    LegClearance lowest{INFINITY, a};
    for (std::size_t k = 0; k <= intervals; ++k) {
      const Vec3 p = a + (b - a) * (static_cast<double>(k) / static_cast<double>(intervals));
      const double above = p.z() - scenario.ground(p.x(), p.y());
      if (above < lowest.metres) lowest = {above, p};
    }
    legs.push_back(lowest);
  }
  return legs;
}

std::size_t lowest_leg(const std::vector<LegClearance>& legs) {
  return static_cast<std::size_t>(
      std::min_element(
          legs.begin(), legs.end(),
          [](const LegClearance& x, const LegClearance& y) { return x.metres < y.metres; }) -
      legs.begin());
}

}  // namespace sprout
