#include "gwo_seeder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "leaders.hpp"
#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/seed_recorder.hpp"

namespace sprout::gwo {

GwoSeeder::GwoSeeder(GwoParams params, Observer observer)
    : params_(params), observer_(std::move(observer)) {
  // The leaders are drawn from the scored pack, so it must hold at least one wolf.
  params_.pack_size = std::max<std::size_t>(1, params_.pack_size);
}

// One iteration is one pack update, as in the reference code: every wolf is scored (an exact
// evaluation, offered to the pool), the leaders are updated, then every wolf moves once. The
// coefficient a falls linearly from 2 over the requested iterations, so the pack explores first
// and closes in on the leaders by the end of the budget; an evaluation or time budget may cut the
// schedule short, an iteration budget is its length. The move made in the last iteration is never
// scored (the reference code does the same): it costs no evaluation.
SeedResult GwoSeeder::seed(const Problem& problem, const SeedRequest& request) const {
  const Scenario& s = problem.scenario();
  const BSplineBasis basis(problem.spline.control_points, problem.spline.degree,
                           s.evaluation.samples);
  const std::size_t interior = problem.spline.control_points - 2;
  const Region region = search_region(s);
  SeedRecorder recorder(problem, request);
  Rng rng(request.seed);
  std::vector<Position> pack = initial_pack(s, region, interior, params_.pack_size, rng);
  Leaders leaders;
  const double schedule = static_cast<double>(std::max<std::size_t>(1, request.budget.iterations));
  for (std::size_t t = 0; recorder.may_continue(); ++t) {
    if (observer_) observer_(t + 1, pack);
    for (const Position& wolf : pack) {
      const Waypoints controls = control_points(s, wolf);
      const double z = recorder.offer_controls(controls);
      Fitness fitness{std::isfinite(z), z};
      if (!fitness.feasible)
        fitness.value = feasibility_penalty(s, basis.evaluate(controls), nullptr);
      leaders.consider(wolf, fitness);
    }
    const double a = 2.0 * (1.0 - static_cast<double>(t) / schedule);
    for (Position& wolf : pack) {
      wolf = move_wolf(wolf, leaders.leader(0), leaders.leader(1), leaders.leader(2), a,
                       params_.max_step, region, rng);
    }
    recorder.end_iteration();
  }
  return recorder.finish();
}

namespace {

std::unique_ptr<Seeder> create_from(const OptionValues& o) {
  return std::make_unique<GwoSeeder>(gwo_options().apply(o));
}

}  // namespace

OptionTable<GwoParams> gwo_options() {
  OptionTable<GwoParams> t;
  t.integer("pack_size", &GwoParams::pack_size, 3, 10000, "wolves in the pack (paper §IV-B: 20)")
      .real("max_step", &GwoParams::max_step, 0, 100000,
            "largest move of a control-point coordinate in one iteration, m (paper §IV-B: 30; 0: "
            "unlimited)");
  return t;
}

SeederInfo gwo_info() {
  return {"gwo",
          "Grey Wolf Optimizer (the paper's GWO baseline): a pack led by its three best wolves "
          "searches the B-spline control points, ranked by Z",
          {"multi_candidate", "stochastic"},
          gwo_options().specs(),
          create_from};
}

}  // namespace sprout::gwo
