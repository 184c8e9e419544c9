#include "rrt/rrt_seeder.hpp"

#include <cmath>

#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/seed_recorder.hpp"
#include "sprout/pipeline/smoothed_offer.hpp"

namespace sprout::rrt {

RrtSeeder::RrtSeeder(RrtParams params, bool smoothing) : params_(params), smoothing_(smoothing) {}

// One iteration is one complete tree build from the start: a build that reaches the target offers
// its path smoothed into a small B-spline, as MSPGPP's (smoothed_offer.hpp; a sampling planner's
// usual post-processing, as OMPL's B-spline smoothing), and the polyline itself only when no
// smoothed try is feasible or smoothing is off; a build that exhausts max_samples offers nothing.
// Threats are solid out to their hard radius (the threat sphere), the radius at which the exact
// model collides, so that a clear tree gives a feasible path. Each build draws from its own split
// stream: the same request seed repeats every tree.
SeedResult RrtSeeder::seed(const Problem& problem, const SeedRequest& request) const {
  const Scenario& s = problem.scenario();
  const ObstacleModel obstacles(s, /*threat_sphere=*/true);
  SeedRecorder recorder(problem, request);
  Rng rng(request.seed);
  while (recorder.may_continue()) {
    Rng tree_rng = rng.split();
    const RrtTree tree = build_tree(s, obstacles, params_, tree_rng);
    if (tree.path && !(smoothing_ && std::isfinite(offer_smoothed(recorder, *tree.path)))) {
      recorder.offer_path(resample_by_arc_length(*tree.path, s.evaluation.samples));
    }
    recorder.end_iteration();
  }
  return recorder.finish();
}

namespace {

std::vector<OptionSpec> rrt_options() {
  const RrtParams d;
  return {
      {"step", "longest tree edge, m (the paper's step size)", OptionKind::real, d.step, 1, 500},
      {"max_samples", "samples one tree build may draw before it gives up", OptionKind::integer,
       static_cast<double>(d.max_samples), 1, 1000000},
      {"goal_bias", "chance that a sample is the target itself", OptionKind::real, d.goal_bias, 0,
       1},
      {"smoothing", "smooth each path into a small B-spline (off: the raw path, as the paper)",
       OptionKind::boolean, 1, 0, 1},
  };
}

std::unique_ptr<Seeder> create_from(const OptionValues& o) {
  RrtParams p;
  p.step = o.real("step");
  p.max_samples = static_cast<std::size_t>(o.integer("max_samples"));
  p.goal_bias = o.real("goal_bias");
  return std::make_unique<RrtSeeder>(p, o.flag("smoothing"));
}

}  // namespace

SeederInfo rrt_info() {
  return {"rrt",
          "rapidly-exploring random tree (the paper's comparison): one tree per iteration, its "
          "path smoothed into a small B-spline (smoothing=off: the raw zigzag path)",
          {"multi_candidate", "uses_terrain", "stochastic"},
          rrt_options(),
          create_from};
}

}  // namespace sprout::rrt
