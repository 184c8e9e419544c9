#include "rrt/rrt_seeder.hpp"

#include <cmath>
#include <cstdio>

#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/seed_recorder.hpp"
#include "sprout/pipeline/smoothed_offer.hpp"

namespace sprout::rrt {

RrtSeeder::RrtSeeder(RrtSeederParams params) : params_(params) {}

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
  const RrtParams tree_params = with_derived_step(params_.tree, s);
  bool reached_any = false;
  while (recorder.may_continue()) {
    Rng tree_rng = rng.split();
    const RrtTree tree = build_tree(s, obstacles, tree_params, tree_rng);
    reached_any = reached_any || tree.path.has_value();
    if (tree.path && !(params_.smoothing && std::isfinite(offer_smoothed(recorder, *tree.path)))) {
      recorder.offer_path(resample_by_arc_length(*tree.path, s.evaluation.samples));
    }
    recorder.end_iteration();
  }
  SeedResult result = recorder.finish();
  if (params_.tree.step == 0) result.derived_options.emplace_back("step", tree_params.step);
  if (!reached_any) {
    // A tree gives up after max_samples samples: more of them, or longer edges, reach further.
    char text[160];
    std::snprintf(text, sizeof text,
                  "no tree of %zu samples with edges of %.4g m reached the target; try --set "
                  "max_samples=%zu, --set step=%.4g or --iterations %zu",
                  tree_params.max_samples, tree_params.step, 4 * tree_params.max_samples,
                  2 * tree_params.step, 2 * result.iterations);
    result.advice = text;
  }
  return result;
}

namespace {

OptionTable<RrtParams> tree_options() {
  OptionTable<RrtParams> t;
  t.real("step", &RrtParams::step, 0, 1e5,
         "longest tree edge, m; 0: 25 m (the paper's) x start-target distance / 993.7 m")
      .integer("max_samples", &RrtParams::max_samples, 1, 1000000,
               "samples one tree build may draw before it gives up")
      .real("goal_bias", &RrtParams::goal_bias, 0, 1, "chance that a sample is the target itself");
  return t;
}

std::unique_ptr<Seeder> create_from(const OptionValues& o) {
  return std::make_unique<RrtSeeder>(rrt_options().apply(o));
}

}  // namespace

OptionTable<RrtSeederParams> rrt_options() {
  OptionTable<RrtSeederParams> t;
  t.include(&RrtSeederParams::tree, tree_options())
      .flag("smoothing", &RrtSeederParams::smoothing,
            "smooth each path into a small B-spline (off: the raw path, as the paper)");
  return t;
}

SeederInfo rrt_info() {
  return {"rrt",
          "rapidly-exploring random tree (the paper's comparison): one tree per iteration, its "
          "path smoothed into a small B-spline (smoothing=off: the raw zigzag path)",
          {"multi_candidate", "uses_terrain", "stochastic"},
          rrt_options().specs(),
          create_from};
}

}  // namespace sprout::rrt
