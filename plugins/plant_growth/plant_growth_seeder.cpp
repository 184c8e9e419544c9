#include "plant_growth_seeder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plant_growth/light_patch.hpp"
#include "plant_growth/plant_growth_options.hpp"
#include "sprout/base/constants.hpp"
#include "sprout/base/parallel_for.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/seed_recorder.hpp"
#include "sprout/pipeline/smoothed_offer.hpp"

namespace sprout::plant_growth {

PlantGrowthSeeder::PlantGrowthSeeder(GrowthParams growth, Strategies strategies)
    : growth_(growth), strategies_(strategies) {
  growth_.threat_sphere = strategies_.threat_sphere;
  growth_.avoidance_cone = strategies_.avoidance_cone;
  growth_.danger_shadow = strategies_.danger_shadow;
}

namespace {

// The runs of one round grow at once (they are independent). The first of a round grows in full
// light, as the paper's runs do; with explore_routes the others are lit from a light patch first.
constexpr std::size_t kRoundRuns = 5;
// A leg toward a light patch, or on from it, that has not reached its end after this many times
// as many growth cycles as the longest run in full light gives up: its buds are circling
// obstacles round the patch, and would otherwise wander until they age out.
constexpr double kPatchCycles = 2;
// Points of a grown path that a smoothing fit matches (fit_control_points' default).
constexpr std::size_t kFitSamples = 200;

// The length a path must stay under to beat the pool's best Z: Z >= b1 * Z1 when every other
// term is non-negative, as the paper's are (a user's term that can go negative makes this a
// heuristic). Infinite before anything is held, or without a weighted length term.
double length_bound(const Objective& objective, const SeedRecorder& recorder) {
  double b1 = 0;
  for (const auto& t : objective.terms()) {
    if (t.term->name() == "length") b1 = t.weight;
  }
  double best = kInfinity;
  for (const Candidate& c : recorder.pool()) best = std::min(best, c.evaluation.total);
  return b1 > 0 ? best / b1 : kInfinity;
}

// The lengths the options left at 0, as the grower derived them (for the report).
void note_derived_lengths(const GrowthParams& given, const GrowthParams& used, SeedResult& r) {
  if (given.search_radius == 0) r.derived_options.emplace_back("search_radius", used.search_radius);
  if (given.bond == 0) r.derived_options.emplace_back("bond", used.bond);
  if (given.step == 0) r.derived_options.emplace_back("step", used.step);
}

std::string metres_text(double m) {
  char text[64];
  if (m >= 10000) {
    std::snprintf(text, sizeof text, "%.1f km", m / 1000);
  } else {
    std::snprintf(text, sizeof text, "%.4g m", m);
  }
  return text;
}

// x to two significant figures, as a value to type ("400", "0.25").
std::string two_figures(double x) {
  if (!(x > 0)) return "0";
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 1);
  char text[64];
  std::snprintf(text, sizeof text, "%.10g", std::round(x / unit) * unit);
  return text;
}

// What to change when no growth run reached the target. A bud lives max_age growths: when those
// cannot span the start-target distance, the step (or max_age) is what blocks; otherwise the
// growth met obstacles it could not pass, and a finer step or more runs may find the way.
std::string growth_advice(const Scenario& s, const GrowthParams& p, std::size_t iterations) {
  const double distance = (s.target - s.start).norm();
  const double reach = p.max_age * p.step;
  if (reach < distance) {
    // A step that crosses the distance in a third of a bud's life, as the derived one does.
    return "its buds live max_age = " + std::to_string(p.max_age) +
           " growths of step = " + metres_text(p.step) + " (" + metres_text(reach) +
           "), short of the " + metres_text(distance) +
           " from start to target; try --set step=" + two_figures(3 * distance / p.max_age) +
           " or a larger --set max_age";
  }
  return "the growth, in steps of " + metres_text(p.step) +
         ", found no way past the obstacles; try --set step=" + two_figures(p.step / 2) +
         " (finer growth passes narrower gaps), --iterations " + std::to_string(2 * iterations) +
         " or another --seeder";
}

}  // namespace

// Scores one grown path: as it is without smoothing, as eq. 29's Bezier curve, or as a small
// B-spline (smoothed_offer.hpp). Returns false when it is infeasible.
bool PlantGrowthSeeder::offer_grown(SeedRecorder& recorder, const Waypoints& raw) const {
  const std::size_t n = recorder.problem().scenario().evaluation.samples;
  if (!strategies_.smoothing) {
    return std::isfinite(recorder.offer_path(resample_by_arc_length(raw, n)));
  }
  if (strategies_.bezier) return std::isfinite(recorder.offer_path(bezier_smooth(raw, n)));
  return std::isfinite(offer_smoothed(recorder, raw));
}

// The last resort, when no smoothed path of the whole seeding was feasible: 2x and 4x the control
// points, which follow the grown path more closely, and then the raw polyline itself (its spline
// needs up to N control points).
void PlantGrowthSeeder::offer_last_resort(SeedRecorder& recorder, const Waypoints& raw) const {
  // Unsmoothed and Bezier paths were scored as they are already: nothing else to try.
  if (!strategies_.smoothing || strategies_.bezier) return;
  const SplineSpec& spline = recorder.problem().spline;
  double z = kInfinity;
  for (std::size_t m = 2 * spline.control_points;
       !std::isfinite(z) && m <= 4 * spline.control_points; m *= 2) {
    z = recorder.offer_controls(
        fit_control_points(raw, m, spline.degree, std::max<std::size_t>(kFitSamples, 2 * m)));
  }
  const std::size_t n = recorder.problem().scenario().evaluation.samples;
  if (!std::isfinite(z)) recorder.offer_path(resample_by_arc_length(raw, n));
}

// Each iteration is one complete growth run from the start (Fig. 7). The runs go in rounds of
// kRoundRuns: the first of a round grows in full light; with explore_routes, each of the others
// is lit first from a light patch drawn in the informed set of the best path held
// (light_patch.hpp), so that the pool, which keeps the best path of each route, fills with routes
// beside the brightest. The runs of a round are independent, each with its own generator and
// patch drawn from the seed in run order, so they may grow on several threads at once; their paths
// are offered in run order, and the result is the same for every thread count.
SeedResult PlantGrowthSeeder::seed(const Problem& problem, const SeedRequest& request) const {
  const Scenario& s = problem.scenario();
  SeedRecorder recorder(problem, request,
                        strategies_.multi_objective ? Ranking::cost : Ranking::length);
  Rng rng(request.seed);
  Grower grower(s, growth_);
  // A run on a large scene can outlast the time budget: it ends there (the round's other runs
  // too), not at the round's end.
  grower.set_stop([&recorder] { return recorder.out_of_time(); });
  const auto may_stand = [&grower](const Vec3& p) { return grower.free_point(p); };
  std::size_t longest_in_light = 0;
  const std::size_t k = std::max<std::size_t>(1, request.candidates);
  std::vector<Waypoints> unsmoothed;  // grown paths no smoothing made feasible (the first k)
  std::vector<std::uint64_t> run_seeds(kRoundRuns);
  std::vector<std::optional<Vec3>> patches(kRoundRuns);
  std::vector<GrowthOutcome> outcomes(kRoundRuns);
  bool reached_any = false;
  while (recorder.may_continue()) {
    const std::size_t runs = std::min(kRoundRuns, recorder.iterations_left());
    const double bound = length_bound(*problem.objective, recorder);
    for (std::size_t t = 0; t < runs; ++t) {
      run_seeds[t] = rng.next();
      patches[t].reset();
      if (t > 0 && strategies_.explore_routes) {
        patches[t] = draw_light_patch(s, bound, may_stand, rng);
      }
    }
    const auto patch_cap =
        static_cast<std::size_t>(kPatchCycles * static_cast<double>(longest_in_light));
    parallel_for(runs, request.threads, [&](std::size_t t) {
      Rng run_rng(run_seeds[t]);
      outcomes[t] =
          patches[t] ? grower.grow_through(run_rng, *patches[t], patch_cap) : grower.grow(run_rng);
    });
    for (std::size_t t = 0; t < runs && (t == 0 || recorder.may_continue()); ++t) {
      const GrowthOutcome& outcome = outcomes[t];
      if (!patches[t] && outcome.path) {
        longest_in_light = std::max(longest_in_light, outcome.cycles);
      }
      reached_any = reached_any || outcome.path.has_value();
      if (outcome.path && !offer_grown(recorder, *outcome.path) && unsmoothed.size() < k) {
        unsmoothed.push_back(*outcome.path);
      }
      recorder.end_iteration();
    }
  }
  if (recorder.pool().empty()) {
    for (const Waypoints& raw : unsmoothed) offer_last_resort(recorder, raw);
  }
  SeedResult result = recorder.finish();
  note_derived_lengths(growth_, grower.params(), result);
  if (!reached_any) result.advice = growth_advice(s, grower.params(), result.iterations);
  return result;
}

namespace {

// Both presets declare the same options; `create` sets every one, so it is the same for both.
SeederInfo plant_growth_info(std::string name, std::string description,
                             const PlantGrowthConfig& preset) {
  const OptionTable<PlantGrowthConfig> table = plant_growth_options(preset);
  return {std::move(name),
          std::move(description),
          {"multi_candidate", "uses_terrain", "stochastic"},
          table.specs(),
          [table](const OptionValues& o) -> std::unique_ptr<Seeder> {
            const PlantGrowthConfig c = table.apply(o);
            return std::make_unique<PlantGrowthSeeder>(c.growth, c.strategies);
          }};
}

}  // namespace

SeederInfo mspgpp_info() {
  return plant_growth_info(
      "mspgpp",
      "multi-strategy plant growth: the paper's MSPGPP (threat spheres, avoidance cone, "
      "B-spline smoothing, paths ranked by Z) with sprout's danger shadow, choice pool and "
      "route exploration",
      mspgpp_preset());
}

SeederInfo pgpp_info() {
  return plant_growth_info("pgpp",
                           "the original plant growth path planner (PGPP): raw growth, shortest "
                           "path kept (with sprout's choice pool)",
                           pgpp_preset());
}

}  // namespace sprout::plant_growth
