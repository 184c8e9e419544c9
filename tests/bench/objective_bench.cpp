// Speed of the objective on a 100-waypoint path of the `paper` scenario (and its DEM variant when
// ../shared/data is beside the project): one exact evaluation, one surrogate value + gradient,
// and the flat-vector form through the B-spline. Results go to docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/path/bspline.hpp"

namespace {

using namespace sprout;

// A feasible route around the paper's threats, sampled at evaluation.samples waypoints.
Waypoints route_controls(const Scenario& s) {
  return {s.start,         {220, 330, 290}, {330, 480, 275}, {470, 520, 265},
          {620, 600, 260}, {760, 700, 255}, s.target};
}

std::shared_ptr<const Scenario> load(bool dem) {
  if (!dem) return std::make_shared<const Scenario>(resolve_scenario("paper"));
  const auto file = std::filesystem::path(SPROUT_SOURCE_DIR) / "examples/scenarios/paper-dem.json";
  return std::make_shared<const Scenario>(load_scenario_file(file));
}

bool dem_available() {
  return std::filesystem::exists(std::filesystem::path(SPROUT_SOURCE_DIR) /
                                 "../shared/data/ChrismasTerrain.tif");
}

void exact(benchmark::State& state) {
  if (state.range(0) && !dem_available()) return state.SkipWithError("no ../shared/data");
  const auto s = load(state.range(0) != 0);
  const Objective objective(s);
  const Waypoints c = route_controls(*s);
  const Waypoints path = BSplineBasis(c.size(), 3, s->evaluation.samples).evaluate(c);
  for (auto _ : state) benchmark::DoNotOptimize(objective.evaluate(path));
  state.counters["Z"] = objective.evaluate(path).total;
}

void exact_total(benchmark::State& state) {
  if (state.range(0) && !dem_available()) return state.SkipWithError("no ../shared/data");
  const auto s = load(state.range(0) != 0);
  const Objective objective(s);
  const Waypoints c = route_controls(*s);
  const Waypoints path = BSplineBasis(c.size(), 3, s->evaluation.samples).evaluate(c);
  for (auto _ : state) benchmark::DoNotOptimize(objective.total(path));
}

void surrogate_with_gradient(benchmark::State& state) {
  if (state.range(0) && !dem_available()) return state.SkipWithError("no ../shared/data");
  const auto s = load(state.range(0) != 0);
  const Objective objective(s);
  const Waypoints c = route_controls(*s);
  const Waypoints path = BSplineBasis(c.size(), 3, s->evaluation.samples).evaluate(c);
  Waypoints grad;
  for (auto _ : state) {
    benchmark::DoNotOptimize(objective.surrogate(path, &grad));
    benchmark::ClobberMemory();
  }
}

void flat_with_gradient(benchmark::State& state) {
  if (state.range(0) && !dem_available()) return state.SkipWithError("no ../shared/data");
  const auto s = load(state.range(0) != 0);
  auto objective = std::make_shared<const Objective>(s);
  const FlatObjective flat(objective, 7, 3);
  const std::vector<double> x = flat.to_vector(route_controls(*s));
  std::vector<double> grad(flat.dimension());
  for (auto _ : state) {
    benchmark::DoNotOptimize(flat(x.data(), grad.data()));
    benchmark::ClobberMemory();
  }
}

}  // namespace

// Argument 0: the `paper` scenario (generated hills); 1: its ChrismasTerrain DEM variant.
BENCHMARK(exact)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(exact_total)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(surrogate_with_gradient)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(flat_with_gradient)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
