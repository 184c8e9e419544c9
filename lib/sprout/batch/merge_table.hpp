#pragma once
// A batch's results as one table (`sprout batch merge`): a row per task in manifest order, done,
// failed or missing, and a summary per (scenario, configuration) by bench's statistics
// (run_statistics.hpp), so that a campaign run as batch tasks is summarised as `sprout bench`
// summarises the same runs. A configuration is everything of a task but its id, scenario and
// seed: seeder, refiner, iterations, evaluations, weights, settings, time limit.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "sprout/batch/manifest.hpp"
#include "sprout/bench/run_statistics.hpp"

namespace sprout {

struct MergeRow {
  std::size_t line = 0, index = 0;
  std::string key;                                      // the id, or line@N
  std::string scenario, seeder, refine, configuration;  // as the manifest names them
  std::uint64_t seed = 0;
  std::size_t iterations = 0;
  std::string status = "missing";  // done, failed, missing
  int exit_code = -1;              // -1 when missing
  std::string reason;              // why it failed
  bool planned = false;            // it has a plan's result (done, or failed with exit 1)
  bool feasible = false;
  double total = 0, length = 0, altitude = 0, threat = 0, maneuver = 0;  // when feasible
  std::size_t evaluations = 0, iterations_to_1pct = 0;
  double seconds = 0;  // seeding plus refinement, as bench counts it
  std::vector<double> history;
  std::string host, start, end;
};

struct MergeSummary {
  std::string scenario, configuration;
  std::size_t tasks = 0, failed = 0, missing = 0;  // rows of the group; failed: without a plan
  RunStatistics statistics;                        // over its planned rows
};

struct MergeTable {
  std::vector<MergeRow> rows;           // manifest order
  std::vector<MergeSummary> summaries;  // scenario by first appearance, then configuration
  std::size_t done = 0, failed = 0, missing = 0;
};

MergeTable merge_results(const Manifest& manifest, const std::filesystem::path& folder);

// line,id,scenario,configuration,seeder,refine,seed,iterations,status,exit_code,feasible,total,
// length,altitude,threat,maneuver,evaluations,iterations_to_1pct,seconds,reason
std::string merge_csv(const MergeTable& table);
// {"tasks": {done, failed, missing}, "summaries": [...], "rows": [...]}
nlohmann::json merge_json(const MergeTable& table);

}  // namespace sprout
