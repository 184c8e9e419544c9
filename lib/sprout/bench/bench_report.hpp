#pragma once
// What `sprout bench` writes: the Table 5 layout as Markdown, every run as CSV and JSON, and the
// figures (convergence, top views) as SVG.
#include <nlohmann/json.hpp>

#include <string>

#include "sprout/bench/bench_harness.hpp"

namespace sprout {

// One table per scenario: seeder, best / median / worst Z, feasible runs, median iterations to
// within 1 % of the final best, median time, median evaluations, and the time ratio to the first
// seeder of the list (MSPGPP in the paper's comparison).
std::string bench_markdown(const BenchResult& result);
// One row per run: scenario, seeder, seed, feasible, Z, Z1..Z4, iterations, evaluations,
// iterations_to_1pct, seconds.
std::string bench_csv(const BenchResult& result);
// Everything, histories and best paths included, and a run's message when it has one.
nlohmann::json bench_json(const BenchResult& result);
// The median over runs of the first-ranked path's Z per iteration (not a running best: PGPP
// ranks by length), one line per seeder (Fig. 10), for one scenario.
std::string bench_convergence_svg(const BenchResult& result, const std::string& scenario);
// Each seeder's best path over the terrain with the threat circles (Fig. 11), for one scenario.
std::string bench_top_view_svg(const BenchResult& result, const Scenario& scenario);

}  // namespace sprout
