#include "plant_growth/plant_growth_options.hpp"

namespace sprout::plant_growth {
namespace {

// The defaults are GrowthParams' own, the ones this implementation settled on
// (docs/algorithms.md), the lengths derived from the scenario.
OptionTable<GrowthParams> growth_options() {
  using G = GrowthParams;
  OptionTable<G> t;
  // The lengths' defaults are 0, derived from the scenario (growth_scale.hpp); the ranges hold
  // what the derivation gives for start and target up to 5000 km apart.
  t.real("search_radius", &G::search_radius, 0, 1e5,
         "radius d of the light search around a bud, m (eq. 13); 0: 5 bond")
      .real("bond", &G::bond, 0, 1e5,
            "side of the light cubes, m (eq. 13); 0: min(step/2, band/6, smallest R_hard/2)")
      .real("step", &G::step, 0, 1e5,
            "length of one growth, m; 0: 20 m x start-target distance / 993.7 m (the paper's)")
      .real("k1", &G::k1, 0, 100,
            "weight of the phototropic pull toward the brightest cube (eq. 17)")
      .real("k2", &G::k2, 0, 100, "weight of the pull toward the target (eq. 17)")
      .real("k3", &G::k3, 0, 100, "weight of the previous growth direction (eq. 17)")
      .real("shadow_factor", &G::shadow_factor, 0, 1,
            "light kept by a cube whose view of the target a threat blocks")
      .integer("branch_age", &G::branch_age, 1, 10000, "growths between branching chances (step 3)")
      .real("branch_probability", &G::branch_probability, 0, 1,
            "chance of a branch at each branching age (step 3)")
      .integer("max_age", &G::max_age, 1, 100000, "cycles a bud lives, growing or waiting (step 3)")
      .integer("max_buds", &G::max_buds, 1, 10000, "live buds grown per cycle, brightest first")
      .integer("choice_pool", &G::choice_pool, 1, 6,
               "growth cube drawn among this many brightest cubes (1: the brightest)");
  return t;
}

OptionTable<Strategies> strategy_options() {
  using S = Strategies;
  OptionTable<S> t;
  t.flag("threat_sphere", &S::threat_sphere, "obstacles grow to their threat sphere (eq. 18)")
      .flag("avoidance_cone", &S::avoidance_cone,
            "turn growth out of the obstacle cone (eqs. 19-28)")
      .flag("danger_shadow", &S::danger_shadow, "dim the light inside danger zones (extension)")
      .flag("smoothing", &S::smoothing, "smooth each grown path (§III-D)")
      .flag("bezier", &S::bezier, "smooth by eq. 29's Bezier curve, not the B-spline")
      .flag("multi_objective", &S::multi_objective,
            "rank paths by the exact Z, not by length (eq. 12)")
      .flag("explore_routes", &S::explore_routes,
            "four runs in five are lit first from a light patch, to reach other routes "
            "(extension)");
  return t;
}

}  // namespace

PlantGrowthConfig mspgpp_preset() {
  PlantGrowthConfig c;
  c.strategies = {true, true, true, true, false, true, true};
  return c;
}

PlantGrowthConfig pgpp_preset() {
  return {};
}

OptionTable<PlantGrowthConfig> plant_growth_options(const PlantGrowthConfig& preset) {
  OptionTable<PlantGrowthConfig> t(preset);
  t.include(&PlantGrowthConfig::growth, growth_options())
      .include(&PlantGrowthConfig::strategies, strategy_options());
  return t;
}

}  // namespace sprout::plant_growth
