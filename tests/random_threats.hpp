#pragma once
// Random threats for the tests that compare an index or a lookup with the plain loop over every
// threat: spheres and cylinders over a square box, of every kind the scenario knows.
#include <cstddef>
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::test {

// `count` random threats over a `side` x `side` m box (centres 50..350 m high), a third of them
// cylinders (half of those endless), some with hard or danger radii of their own (a danger radius
// below the hard one among them).
inline std::vector<Threat> random_threats(std::size_t count, double side, Rng& rng) {
  std::vector<Threat> threats;
  for (std::size_t i = 0; i < count; ++i) {
    Threat t;
    t.center = Vec3(rng.uniform(0, side), rng.uniform(0, side), rng.uniform(50, 350));
    t.radius = rng.uniform(3, 60);
    if (rng.uniform() < 1.0 / 3) {
      t.shape = ThreatShape::cylinder;
      if (rng.uniform() < 0.5) {
        t.z_min = rng.uniform(0, 200);
        t.z_max = t.z_min + rng.uniform(20, 200);
      }
    }
    const double pick = rng.uniform();
    if (pick < 0.1) t.hard_radius = t.radius * rng.uniform(1.0, 3.0);
    if (pick > 0.9) t.danger_radius = t.radius * rng.uniform(0.5, 4.0);
    threats.push_back(t);
  }
  return threats;
}

}  // namespace sprout::test
