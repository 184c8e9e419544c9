#pragma once
// A batch's results in OMPL's benchmark log format, one experiment (one log file) per scenario
// and one planner per configuration, so that OMPL's `ompl_benchmark_statistics` (Debian:
// ompl-demos) reads them into its SQLite database next to OMPL's own runs, for Planner Arena.
// The format is what that script parses (docs/batch.md, "OMPL's benchmark database"): its
// parser reads one experiment per file, splits experiment properties at " = ", and each run's
// values at "; ", a value after each.
#include <string>
#include <vector>

#include "sprout/batch/merge_table.hpp"

namespace sprout {

struct OmplLogHeader {
  std::string version;  // sprout's
  std::string host;
  std::string date;  // "YYYY-MM-DD HH:MM:SS"
};

// The scenarios of the table, in its order: one experiment each.
std::vector<std::string> ompl_experiments(const MergeTable& table);

// The log of one scenario's planned runs: per run seed, solved, cost (the best Z; empty when
// not solved), Z1..Z4, time (seconds), evaluations and iterations to within 1 %.
std::string ompl_log(const MergeTable& table, const std::string& scenario,
                     const OmplLogHeader& header);

}  // namespace sprout
