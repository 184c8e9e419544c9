// The plant-growth measurements of docs/algorithms.md: MSPGPP against PGPP and the strategy
// ablation (paper Fig. 5-6, 9), 10 seeds each, on the `paper` scenario and its DEM variant.
// Prints Markdown tables. Usage: sprout_bench_plant_growth [--seeds N] [--iterations N]
// [--threads N] [--only LABEL]: threads of each seeding (default 1), and one variant alone.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "sprout/io/scenario_io.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

namespace {

using namespace sprout;

struct Variant {
  std::string label;
  std::string seeder;
  std::vector<std::string> settings;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Settings {
  int seeds = 10;
  std::size_t iterations = 200;
  std::size_t threads = 1;
  std::string only;
};

void measure(const Scenario& scenario, const std::vector<Variant>& variants, const Settings& run) {
  const SeederRegistry registry = builtin_seeder_registry();
  auto objective = std::make_shared<const Objective>(std::make_shared<const Scenario>(scenario));
  const Problem problem{objective, SplineSpec{}};
  std::printf("\n### %s, %d seeds, %zu iterations, %zu thread(s)\n\n", scenario.name.c_str(),
              run.seeds, run.iterations, run.threads);
  std::printf(
      "| variant | median Z | best Z | worst Z | runs feasible | infeasible candidates scored "
      "| median iterations to within 1 %% | median routes held | median time, s |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& v : variants) {
    if (!run.only.empty() && v.label != run.only) continue;
    OptionValues options = registry.default_options(v.seeder);
    for (const auto& a : v.settings) options.assign(a);
    const auto seeder = registry.create(v.seeder, options);
    std::vector<double> z, to_best, seconds, routes;
    std::size_t feasible = 0, infeasible = 0, offers = 0;
    for (int seed = 1; seed <= run.seeds; ++seed) {
      const SeedResult r =
          seeder->seed(problem, SeedRequest{static_cast<std::uint64_t>(seed),
                                            Budget{run.iterations, 0, 0}, 5, run.threads});
      seconds.push_back(r.seconds);
      infeasible += r.infeasible_offers;
      offers += r.evaluations;
      if (!r.found()) continue;
      ++feasible;
      z.push_back(r.candidates.front().evaluation.total);
      routes.push_back(static_cast<double>(r.candidates.size()));  // one per route
      to_best.push_back(static_cast<double>(r.iterations_to_within(0.01)));
    }
    const double best = z.empty() ? 0 : *std::min_element(z.begin(), z.end());
    const double worst = z.empty() ? 0 : *std::max_element(z.begin(), z.end());
    std::printf("| %s | %.1f | %.1f | %.1f | %zu/%d | %zu of %zu | %.0f | %.0f | %.3f |\n",
                v.label.c_str(), median(z), best, worst, feasible, run.seeds, infeasible, offers,
                median(to_best), median(routes), median(seconds));
  }
}

}  // namespace

int main(int argc, char** argv) {
  Settings run;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seeds")) run.seeds = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--iterations")) {
      run.iterations = std::strtoul(argv[i + 1], nullptr, 10);
    }
    if (!std::strcmp(argv[i], "--threads")) run.threads = std::strtoul(argv[i + 1], nullptr, 10);
    if (!std::strcmp(argv[i], "--only")) run.only = argv[i + 1];
  }
  const std::vector<Variant> variants = {
      {"mspgpp", "mspgpp", {}},
      {"pgpp", "pgpp", {}},
      {"pgpp + threat_sphere", "pgpp", {"threat_sphere=on"}},
      {"pgpp + avoidance_cone", "pgpp", {"avoidance_cone=on"}},
      {"pgpp + smoothing", "pgpp", {"smoothing=on"}},
      {"pgpp + danger_shadow", "pgpp", {"danger_shadow=on"}},
      {"pgpp + multi_objective", "pgpp", {"multi_objective=on"}},
      {"pgpp + explore_routes", "pgpp", {"explore_routes=on"}},
      {"pgpp + cone + smoothing (Fig. 5-6)", "pgpp", {"avoidance_cone=on", "smoothing=on"}},
      {"mspgpp, Bezier smoothing (eq. 29)", "mspgpp", {"bezier=on"}},
      {"mspgpp - threat_sphere", "mspgpp", {"threat_sphere=off"}},
      {"mspgpp - avoidance_cone", "mspgpp", {"avoidance_cone=off"}},
      {"mspgpp - danger_shadow", "mspgpp", {"danger_shadow=off"}},
      {"mspgpp - smoothing", "mspgpp", {"smoothing=off"}},
      {"mspgpp - multi_objective", "mspgpp", {"multi_objective=off"}},
      {"mspgpp - explore_routes", "mspgpp", {"explore_routes=off"}},
      {"mspgpp, choice_pool 1 (always the brightest cube)", "mspgpp", {"choice_pool=1"}},
  };
  measure(resolve_scenario("paper"), variants, run);
  const auto dem = std::filesystem::path(SPROUT_SOURCE_DIR) / "examples/scenarios/paper-dem.json";
  if (std::filesystem::exists(std::filesystem::path(SPROUT_SOURCE_DIR) /
                              "../shared/data/ChrismasTerrain.tif")) {
    measure(load_scenario_file(dem), variants, run);
  } else {
    std::printf("\n(paper-dem skipped: ../shared/data is not beside the project)\n");
  }
  return 0;
}
