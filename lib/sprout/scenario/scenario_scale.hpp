#pragma once
// The sizes of a scenario that the seeders' lengths scale with (docs/algorithms.md, "Defaults that
// scale with the problem"). The paper tuned its step lengths on one map, 994 m from start to
// target: a seeder that keeps them in metres on a 20 km map grows a thousand steps where the
// paper grew fifty, and its buds die long before they arrive. So the seeders' default lengths are
// the paper's, scaled by how far this scenario's start is from its target.
#include "sprout/scenario/scenario.hpp"

namespace sprout {

struct ScenarioScale {
  double distance = 0;  // |target - start|, m
  // Thickness of the layer where a node may stand: the altitude band, within the box's z range
  // for an absolute band (for a band above the terrain, the band itself), m.
  double band = 0;
  // The smallest collision radius R_hard among the threats (cost-model §2); +inf without threats.
  double smallest_hard_radius = 0;
};

ScenarioScale scale_of(const Scenario& scenario);

// The paper's start-target distance, |(850, 750, 250) - (100, 100, 300)| = 993.7 m (Table 1): the
// map its step lengths were chosen for.
double paper_distance();

// paper_length * scale.distance / paper_distance(): a length the paper gives for its map, for this
// one. Exactly paper_length on the paper's endpoints.
double scaled_from_paper(double paper_length, const ScenarioScale& scale);

}  // namespace sprout
