#pragma once
// Particle swarm optimisation (the paper's PSO baseline, §IV-B) over the interior control points
// of the B-spline that carries every candidate.
//
// Why the control points: they are the parametrization the refiners optimise (FlatObjective), so a
// PSO candidate hands over to a refiner as it is; a clamped cubic B-spline is smooth whatever the
// particle, so the swarm does not waste itself on zig-zags the maneuver term would punish; and the
// dimension is fixed (3 (M-2)), which a swarm of vectors needs. Start and target are pinned.
#include "sprout/pipeline/option_table.hpp"
#include "sprout/pipeline/seeder.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::pso {

// Defaults: the paper's settings (swarm 500, w = 1 damped by 0.98 per iteration, c1 = c2 = 1.5);
// velocity_clamp and init_jitter are this implementation's.
struct PsoParams {
  std::size_t swarm = 500;
  double inertia = 1.0;
  double damping = 0.98;        // w is multiplied by this after every swarm update
  double c1 = 1.5, c2 = 1.5;    // individual and social learning factors
  double velocity_clamp = 0.1;  // |v| per axis at most this fraction of the box extent
  double init_jitter = 0.02;    // per-control-point noise of the start, fraction of the extent
};

class PsoSeeder final : public Seeder {
 public:
  explicit PsoSeeder(PsoParams params) : params_(params) {}
  // Iteration 1 scores the initial swarm; every later iteration is one swarm update, and every
  // iteration scores each particle once by the exact Z (swarm evaluations per iteration).
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  PsoParams params_;
};

// The options of "pso", on PsoParams (its defaults are theirs).
OptionTable<PsoParams> pso_options();
// The registry entry "pso".
SeederInfo pso_info();

}  // namespace sprout::pso
