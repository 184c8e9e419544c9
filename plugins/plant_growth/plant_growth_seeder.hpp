#pragma once
// The plant-growth seeder: MaxIt growth runs (growth.hpp), each path smoothed and scored by the
// exact Z, the best of each route kept (paper Fig. 7). `pgpp` and `mspgpp` are two presets of it
// that differ only in the seven strategy switches of Strategies: the paper's four (threat sphere,
// avoidance cone, smoothing, multi-objective ranking), eq. 29's Bezier form of the smoothing, and
// sprout's danger shadow and route exploration (docs/algorithms.md says which is whose).
#include "growth.hpp"
#include "sprout/pipeline/seed_recorder.hpp"
#include "sprout/pipeline/seeder.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::plant_growth {

struct Strategies {
  bool threat_sphere = false;    // §III-B, eq. 18
  bool avoidance_cone = false;   // §III-C, eqs. 19-28
  bool danger_shadow = false;    // growth shuns danger zones (sprout's extension)
  bool smoothing = false;        // §III-D: a B-spline through the grown path
  bool bezier = false;           // smoothing by eq. 29 as printed (a Bezier curve) instead
  bool multi_objective = false;  // rank paths by the exact Z (eq. 12) rather than by length
  // Runs lit first from a light patch, to reach other routes (light_patch.hpp; sprout's extension).
  bool explore_routes = false;
};

class PlantGrowthSeeder final : public Seeder {
 public:
  PlantGrowthSeeder(GrowthParams growth, Strategies strategies);
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  bool offer_grown(SeedRecorder& recorder, const Waypoints& raw) const;
  void offer_last_resort(SeedRecorder& recorder, const Waypoints& raw) const;

  GrowthParams growth_;
  Strategies strategies_;
};

// The registry entries "mspgpp" (every switch on but bezier) and "pgpp" (all off).
SeederInfo mspgpp_info();
SeederInfo pgpp_info();

}  // namespace sprout::plant_growth
