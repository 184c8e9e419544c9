#include "pso_seeder.hpp"

#include <cmath>

#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/pipeline/initial_detours.hpp"
#include "sprout/pipeline/seed_recorder.hpp"
#include "swarm.hpp"

namespace sprout::pso {
namespace {

// Scores particle i where it stands. The recorder evaluates its path exactly and offers it to the
// pool (an infeasible offer is only counted). An infeasible particle is ranked by its feasibility
// penalty, computed here on the sampled path: a measure of depth, not an objective evaluation.
void score_particle(Swarm& swarm, std::size_t i, const FlatObjective& flat,
                    SeedRecorder& recorder) {
  const Waypoints control = flat.control_points(swarm.particle(i).position.data());
  const double z = recorder.offer_controls(control);
  if (std::isfinite(z)) {
    swarm.score(i, Fitness{true, z});
  } else {
    const Scenario& s = flat.objective().scenario();
    swarm.score(i, Fitness{false, feasibility_penalty(s, flat.basis().evaluate(control), nullptr)});
  }
}

// The velocity clamp per coordinate: a fraction of the box extent along that coordinate's axis.
std::vector<double> max_speeds(const FlatObjective& flat, double fraction) {
  const std::vector<double> lo = flat.lower_bounds(), hi = flat.upper_bounds();
  std::vector<double> v(lo.size());
  for (std::size_t d = 0; d < v.size(); ++d) v[d] = fraction * (hi[d] - lo[d]);
  return v;
}

}  // namespace

SeedResult PsoSeeder::seed(const Problem& problem, const SeedRequest& request) const {
  const FlatObjective flat(problem.objective, problem.spline.control_points, problem.spline.degree);
  SeedRecorder recorder(problem, request);
  Rng rng(request.seed);
  Swarm swarm(initial_detours(flat, params_.swarm, params_.init_jitter, rng), flat.lower_bounds(),
              flat.upper_bounds(), max_speeds(flat, params_.velocity_clamp));
  Motion motion{params_.inertia, params_.c1, params_.c2};
  bool first = true;
  // The budget is checked between iterations only: an iteration always scores the whole swarm.
  while (recorder.may_continue()) {
    if (!first) {
      swarm.move(motion, rng);
      motion.inertia *= params_.damping;
    }
    first = false;
    for (std::size_t i = 0; i < swarm.size(); ++i) score_particle(swarm, i, flat, recorder);
    recorder.end_iteration();
  }
  return recorder.finish();
}

namespace {

std::unique_ptr<Seeder> create_from(const OptionValues& o) {
  return std::make_unique<PsoSeeder>(pso_options().apply(o));
}

}  // namespace

OptionTable<PsoParams> pso_options() {
  using P = PsoParams;
  OptionTable<P> t;
  t.integer("swarm", &P::swarm, 2, 100000,
            "particles (paper: 500); each iteration scores every one")
      .real("inertia", &P::inertia, 0, 2, "inertia weight w of the first update (paper: 1)")
      .real("damping", &P::damping, 0, 1,
            "w is multiplied by this after every update (paper: 0.98)")
      .real("c1", &P::c1, 0, 4,
            "individual learning factor, pull toward the particle's best (paper: 1.5)")
      .real("c2", &P::c2, 0, 4, "social learning factor, pull toward the swarm's best (paper: 1.5)")
      .real("velocity_clamp", &P::velocity_clamp, 0.001, 1,
            "largest step per update, fraction of the box extent per axis")
      .real("init_jitter", &P::init_jitter, 0, 1,
            "noise on each initial control point, fraction of the box extent");
  return t;
}

SeederInfo pso_info() {
  return {"pso",
          "particle swarm over the B-spline's interior control points (the paper's PSO "
          "baseline), ranked by Z, infeasible particles by penalty",
          {"multi_candidate", "stochastic"},
          pso_options().specs(),
          create_from};
}

}  // namespace sprout::pso
