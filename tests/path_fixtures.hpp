#pragma once
// Paths over the built-in `paper` scenario for gradient and agreement tests.
#include <random>

#include "sprout/path/bspline.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::test {

// Control points of a route that passes through the danger zones of threats 0 and 1 of `paper`
// without touching their hard radii, jittered by up to `jitter` metres (fixed seed).
inline Waypoints paper_route_controls(const Scenario& s, double jitter, unsigned seed) {
  Waypoints c = {s.start,         {220, 330, 290}, {330, 480, 275}, {470, 520, 265},
                 {620, 600, 260}, {760, 700, 255}, s.target};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (std::size_t i = 1; i + 1 < c.size(); ++i) c[i] += Vec3(u(rng), u(rng), u(rng));
  return c;
}

inline Waypoints paper_route(const Scenario& s, double jitter = 0, unsigned seed = 1) {
  const Waypoints c = paper_route_controls(s, jitter, seed);
  return BSplineBasis(c.size(), 3, s.evaluation.samples).evaluate(c);
}

}  // namespace sprout::test
