#include "plant_growth_seeder.hpp"

#include <cmath>

#include "sprout/bspline.hpp"
#include "sprout/seed_recorder.hpp"

namespace sprout::plant_growth {

PlantGrowthSeeder::PlantGrowthSeeder(GrowthParams growth, Strategies strategies)
    : growth_(growth), strategies_(strategies) {
  growth_.threat_sphere = strategies_.threat_sphere;
  growth_.avoidance_cone = strategies_.avoidance_cone;
  growth_.danger_shadow = strategies_.danger_shadow;
}

// Each iteration is one complete growth run from the start (Fig. 7). Grown paths hug the obstacle
// radius, so a smooth curve through them can cut into an obstacle the polyline avoided: the
// smoothing then tightens (a B-spline with 2x, then 4x the control points, following the
// polyline more closely) and, if even that is infeasible, the raw polyline at N waypoints is
// scored. Every try is an exact evaluation and is counted.
SeedResult PlantGrowthSeeder::seed(const Problem& problem, const SeedRequest& request) const {
  const Scenario& s = problem.scenario();
  const std::size_t n = s.evaluation.samples;
  SeedRecorder recorder(problem, request,
                        strategies_.multi_objective ? Ranking::cost : Ranking::length);
  Rng rng(request.seed);
  while (recorder.may_continue()) {
    const GrowthOutcome outcome = grow(s, growth_, rng);
    if (outcome.path) {
      const Waypoints& raw = *outcome.path;
      if (!strategies_.smoothing) {
        recorder.offer_path(resample_by_arc_length(raw, n));
      } else {
        double z = 0;
        if (strategies_.bezier) {
          z = recorder.offer_path(bezier_smooth(raw, n));
        } else {
          const SplineSpec& spline = problem.spline;
          z = recorder.offer_controls(
              fit_control_points(raw, spline.control_points, spline.degree));
          for (std::size_t m = 2 * spline.control_points;
               !std::isfinite(z) && m <= 4 * spline.control_points; m *= 2) {
            const Waypoints tight =
                fit_control_points(raw, m, spline.degree, std::max<std::size_t>(200, 2 * m));
            z = recorder.offer_controls(tight);
          }
        }
        if (!std::isfinite(z)) recorder.offer_path(resample_by_arc_length(raw, n));
      }
    }
    recorder.end_iteration();
  }
  return recorder.finish();
}

namespace {

// The growth options, with the defaults this implementation settled on (docs/algorithms.md).
std::vector<OptionSpec> growth_options() {
  const GrowthParams d;
  return {
      {"search_radius", "radius d of the light search around a bud, m (eq. 13)", OptionKind::real,
       d.search_radius, 5, 1000},
      {"bond", "side of the light cubes, m (eq. 13)", OptionKind::real, d.bond, 1, 200},
      {"step", "length of one growth, m", OptionKind::real, d.step, 1, 500},
      {"k1", "weight of the phototropic pull toward the brightest cube (eq. 17)", OptionKind::real,
       d.k1, 0, 100},
      {"k2", "weight of the pull toward the target (eq. 17)", OptionKind::real, d.k2, 0, 100},
      {"k3", "weight of the previous growth direction (eq. 17)", OptionKind::real, d.k3, 0, 100},
      {"shadow_factor", "light kept by a cube whose view of the target a threat blocks",
       OptionKind::real, d.shadow_factor, 0, 1},
      {"branch_age", "growths between branching chances (step 3)", OptionKind::integer,
       static_cast<double>(d.branch_age), 1, 10000},
      {"branch_probability", "chance of a branch at each branching age (step 3)", OptionKind::real,
       d.branch_probability, 0, 1},
      {"max_age", "cycles a bud lives, growing or waiting (step 3)", OptionKind::integer,
       static_cast<double>(d.max_age), 1, 100000},
      {"max_buds", "live buds grown per cycle, brightest first", OptionKind::integer,
       static_cast<double>(d.max_buds), 1, 10000},
      {"choice_pool", "growth cube drawn among this many brightest cubes (1: the brightest)",
       OptionKind::integer, 6, 1, 6},
  };
}

std::vector<OptionSpec> all_options(const Strategies& preset) {
  auto options = growth_options();
  auto flag = [](const char* name, const char* text, bool on) {
    return OptionSpec{name, text, OptionKind::boolean, on ? 1.0 : 0.0, 0, 1};
  };
  options.push_back(flag("threat_sphere", "obstacles grow to their threat sphere (eq. 18)",
                         preset.threat_sphere));
  options.push_back(flag("avoidance_cone", "turn growth out of the obstacle cone (eqs. 19-28)",
                         preset.avoidance_cone));
  options.push_back(
      flag("danger_shadow", "dim the light inside danger zones (extension)", preset.danger_shadow));
  options.push_back(flag("smoothing", "smooth each grown path (§III-D)", preset.smoothing));
  options.push_back(
      flag("bezier", "smooth by eq. 29's Bezier curve, not the B-spline", preset.bezier));
  options.push_back(flag("multi_objective", "rank paths by the exact Z, not by length (eq. 12)",
                         preset.multi_objective));
  return options;
}

std::unique_ptr<Seeder> create_from(const OptionValues& o) {
  GrowthParams g;
  g.search_radius = o.real("search_radius");
  g.bond = o.real("bond");
  g.step = o.real("step");
  g.k1 = o.real("k1");
  g.k2 = o.real("k2");
  g.k3 = o.real("k3");
  g.shadow_factor = o.real("shadow_factor");
  g.branch_age = static_cast<int>(o.integer("branch_age"));
  g.branch_probability = o.real("branch_probability");
  g.max_age = static_cast<int>(o.integer("max_age"));
  g.max_buds = static_cast<std::size_t>(o.integer("max_buds"));
  g.choice_pool = static_cast<std::size_t>(o.integer("choice_pool"));
  Strategies st;
  st.threat_sphere = o.flag("threat_sphere");
  st.avoidance_cone = o.flag("avoidance_cone");
  st.danger_shadow = o.flag("danger_shadow");
  st.smoothing = o.flag("smoothing");
  st.bezier = o.flag("bezier");
  st.multi_objective = o.flag("multi_objective");
  return std::make_unique<PlantGrowthSeeder>(g, st);
}

}  // namespace

SeederInfo mspgpp_info() {
  Strategies all{true, true, true, true, false, true};
  return {"mspgpp",
          "multi-strategy plant growth (the paper's MSPGPP): threat spheres, avoidance cone, "
          "B-spline smoothing, paths ranked by Z",
          {"multi_candidate", "uses_terrain", "stochastic"},
          all_options(all),
          create_from};
}

SeederInfo pgpp_info() {
  return {"pgpp",
          "the original plant growth path planner (PGPP): raw growth, shortest path kept",
          {"multi_candidate", "uses_terrain", "stochastic"},
          all_options(Strategies{}),
          create_from};
}

}  // namespace sprout::plant_growth
