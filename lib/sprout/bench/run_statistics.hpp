#pragma once
// The statistics of a set of runs of one configuration on one scenario: best, median and worst Z
// over the feasible runs, the feasible count, the median time, evaluations and iterations to 1 %,
// and the median convergence curve. `sprout bench` and `sprout batch merge` both summarise
// through this, so that a campaign split into batch tasks gives the numbers bench gives.
#include <cstddef>
#include <vector>

namespace sprout {

// One run, as the statistics need it.
struct RunFigures {
  bool feasible = false;
  double z = 0;  // the best Z; read only when feasible
  double seconds = 0;
  double evaluations = 0;
  double iterations_to_1pct = 0;                 // read only when feasible
  const std::vector<double>* history = nullptr;  // best Z per iteration; null: none
};

struct RunStatistics {
  std::size_t runs = 0, feasible_runs = 0;
  double best = 0, median = 0, worst = 0;  // over feasible runs; +inf when none
  double median_iterations_to_1pct = 0, median_seconds = 0, median_evaluations = 0;
  std::vector<double> median_history;  // per iteration, the median over runs (inf counts as inf)
  std::size_t best_run = 0;            // index into the runs given of the lowest Z
};

RunStatistics run_statistics(const std::vector<RunFigures>& runs);

// The median; of an even count the mean of the middle two, unless one is infinite (then it).
// 0 for none.
double median_of(std::vector<double> values);

}  // namespace sprout
