#pragma once
// Random threats for the tests that compare an index or a lookup with the plain loop over every
// threat: spheres and cylinders over a square box, of every kind the scenario knows.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/scenario/scenario.hpp"
#include "sprout/scenario/threat_index.hpp"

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

// A scenario over a `side` x `side` x 400 m box, without a terrain, from (10, 10, 200) to the far
// corner at 200 m, with `count` random_threats drawn from `seed`. index_every: its threat index
// built whatever the count (min_indexed 0), so that the tree answers even for one threat;
// otherwise the index is whatever build_derived makes.
inline std::shared_ptr<Scenario> random_threat_scene(std::size_t count, double side,
                                                     std::uint64_t seed, bool index_every) {
  Rng rng(seed);
  auto s = std::make_shared<Scenario>();
  s->name = "random";
  s->bounds.min = Vec3(0, 0, 0);
  s->bounds.max = Vec3(side, side, 400);
  s->start = Vec3(10, 10, 200);
  s->target = Vec3(side - 10, side - 10, 200);
  s->altitude.min = 0;
  s->altitude.max = 400;
  s->threats = random_threats(count, side, rng);
  build_derived(*s);
  if (index_every) s->threat_index = std::make_shared<const ThreatIndex>(s->zones, 0);
  return s;
}

}  // namespace sprout::test
