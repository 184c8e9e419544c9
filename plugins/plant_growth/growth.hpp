#pragma once
// One growth run of the plant-growth planner (paper §III-A steps 1-6, with the MSPGPP strategies
// of §III-B and §III-C as switches): buds grow from the start toward the light (the target) until
// one reaches it; the path is read back through the parents. Smoothing, scoring and the
// iterations of §III-D/Fig. 7 are the seeder's job (plant_growth_seeder.cpp), not this file's.
#include <cstddef>
#include <functional>
#include <optional>

#include "plant_growth/cube_lattice.hpp"
#include "plant_growth/threat_lookup.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/base/types.hpp"
#include "sprout/path/obstacle_model.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::plant_growth {

struct GrowthParams {
  // Light field (eqs. 13-15): cubes of side `bond` within radius `search_radius` of a bud.
  // Lengths left at 0 are derived from the scenario (growth_scale.hpp): on the paper's map 50 m,
  // 10 m and a step of 20 m.
  double search_radius = 0;    // d, m
  double bond = 0;             // cube side, m
  double shadow_factor = 0.5;  // light of a cube whose line of sight to the target a threat blocks
  // Growth vector (eq. 17), on unit vectors: K1 toward the brightest cube, K2 toward the target,
  // K3 along the bud's previous growth.
  double k1 = 2.0, k2 = 0.1, k3 = 0.1;
  double step = 0;  // length of one growth, m
  // Branching (step 3, eq. 16): every `branch_age` growths a bud may spawn a new bud with
  // probability `branch_probability`, toward a cube drawn with probability Lsum / sum Lsum.
  int branch_age = 8;
  double branch_probability = 0.2;
  // Cycles a bud lives: 150 growths are three times the start-target distance at the derived
  // step (50 growths across), as 150 growths of 20 m are on the paper's map.
  int max_age = 150;
  std::size_t max_buds = 16;  // at most this many live buds grow per cycle (the brightest)
  std::size_t max_cycles = 2000;
  // Strategies (the switches that turn PGPP into MSPGPP).
  bool threat_sphere = false;   // obstacles are their hard radius R_hard (eq. 18) instead of R_o
  bool avoidance_cone = false;  // eqs. 19-28: turn growth out of the nearest threat's cone
  // Cubes inside a danger zone (l < L) are dimmed too, by shadow_factor^depth, depth rising from 0
  // at the zone's edge to 1 at R_hard (MSPGPP's threat level made visible to the growth; an
  // extension, see docs/algorithms.md).
  bool danger_shadow = false;
  // The growth cube is drawn among this many brightest cubes (eq. 16 restricted to them); 1
  // always takes the brightest, as the paper does. At most LightField::kBrightest (6). 6 so that
  // the runs of one seeding differ (docs/algorithms.md).
  std::size_t choice_pool = 6;
};

struct GrowthOutcome {
  std::optional<Waypoints> path;      // start ... target, when a bud reached the target
  std::size_t cycles = 0;             // growth cycles run
  std::size_t nodes = 0;              // nodes grown
  std::size_t light_evaluations = 0;  // cube light values computed (a cost measure)
};

// Deterministic given the scenario, the parameters and the generator's state (rng is drawn only
// for branching, its roulette, and the rare tie of a growth aimed dead at a threat's centre).
// The run's obstacles are the threats at R_o, or at radii.hard with threat_sphere, the box, the
// altitude band and the terrain + R_u (obstacle_model.hpp); every growth is checked at the
// scenario's check-node spacing, so a path is clear of them node by node (with threat_sphere it
// passes assess_safety's threat check). A path is nullopt when every bud died (age > max_age) or
// max_cycles ran out; a search range with no cube (search_radius too small for bond) lights
// nothing and grows nothing. search_radius, bond and step left at 0 are derived from the scenario
// (growth_scale.hpp). Throws std::invalid_argument when one is negative or not finite, or
// branch_age is not positive.
GrowthOutcome grow(const Scenario& scenario, const GrowthParams& params, Rng& rng);

// What the runs of one seeding share: the parameters (checked once, as grow() checks them), the
// obstacle model and the light field's cube lattice. grow(rng) is one run, as the free function.
class Grower {
 public:
  Grower(const Scenario& scenario, const GrowthParams& params);
  // One run. max_cycles, when not 0, tightens params.max_cycles for this run.
  GrowthOutcome grow(Rng& rng, std::size_t max_cycles = 0) const;
  // A run lit first from a light patch (light_patch.hpp) and then from the target: a growth from
  // the start to the patch, then one from the patch on to the target, each a run of its own with
  // at most max_cycles cycles (when not 0). The path is the two joined; nullopt when either fails.
  GrowthOutcome grow_through(Rng& rng, const Vec3& patch, std::size_t max_cycles = 0) const;
  // Asked once per growth cycle of every run; true ends the run there, without a path (the
  // seeder's time budget or a stop request: a run on a large scene may take longer than either
  // may wait). Thread-safe, since runs grow in parallel. Unset: runs end by their own rules.
  void set_stop(std::function<bool()> stop) { stop_ = std::move(stop); }
  // Whether a node may stand at p (ObstacleModel::free_point).
  bool free_point(const Vec3& p) const { return model_.free_point(p); }
  // The parameters the runs use: the given ones with the derived lengths filled in.
  const GrowthParams& params() const { return params_; }

 private:
  const Scenario& scenario_;
  GrowthParams params_;
  ObstacleModel model_;
  CubeLattice lattice_;
  ThreatLookup lookup_;  // the threats near a bud, for every run and leg (they share the zones)
  std::function<bool()> stop_;
};

}  // namespace sprout::plant_growth
