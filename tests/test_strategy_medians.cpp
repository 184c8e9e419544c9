// MSPGPP against PGPP, and strategy switches whose effect is a shift of the seed Z, compared as
// medians over seeds on `paper` (test_strategies.cpp checks each switch's mechanism on one run).
//
// Why the margins hold (docs/algorithms.md, "The seeder alone and its ablation", 10 seeds x 200
// iterations): in each pair below, every one of the 10 runs of the better variant
// scored below every one of the 10 runs of the worse, by at least the factor quoted, and each
// test asks for a smaller factor. Model: the runs of a seed are independent draws; a run "crosses"
// when it lands beyond the asked factor. 0 of 10 runs crossed, so the rate q of crossing is below
// 1 - 0.05^(1/10) = 0.26 at 95 % confidence; the median of 5 seeds crosses only when 3 of 5 runs
// do: sum_{k>=3} C(5,k) q^k (1-q)^(5-k) <= 11 % at that bound, and 0.86 % at q = 0.1. The asked
// factors sit far inside the measured gaps, so q is much nearer 0 than its bound. The runs here
// are shorter (60 iterations), which leaves each seeder further from its final Z.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scenario_fixtures.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

using namespace sprout;

namespace {

constexpr std::uint64_t kMedianSeeds = 5;

// The median over seeds 1..5 of the best candidate's Z (or one of its terms), 60 iterations.
double median_best_z(const std::string& seeder, const std::vector<std::string>& settings,
                     const char* term = nullptr) {
  const SeederRegistry registry = builtin_seeder_registry();
  OptionValues options = registry.default_options(seeder);
  for (const auto& s : settings) options.assign(s);
  const auto instance = registry.create(seeder, options);
  const Problem problem = test::paper_problem();
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= kMedianSeeds; ++seed) {
    const SeedResult r = instance->seed(problem, SeedRequest{seed, Budget{60, 0, 0}, 5});
    REQUIRE(r.found());
    const Evaluation& e = r.candidates.front().evaluation;
    best.push_back(term ? e.term(term) : e.total);
  }
  std::nth_element(best.begin(), best.begin() + 2, best.end());
  return best[2];
}

}  // namespace

TEST_CASE("strategy medians: MSPGPP beats PGPP on paper by at least a factor of 2") {
  // Measured: worst MSPGPP run 1150.8, best PGPP run 8115.5, a factor of 7 (medians 1139.7 and
  // 9168.0, a factor of 8). A factor of 2 keeps 3.5x room.
  const double mspgpp = median_best_z("mspgpp", {});
  const double pgpp = median_best_z("pgpp", {});
  CAPTURE(mspgpp);
  CAPTURE(pgpp);
  CHECK(2 * mspgpp < pgpp);
}

TEST_CASE("strategy medians: danger_shadow lowers PGPP's median Z") {
  // Measured: worst PGPP + danger_shadow run 4731.7, best PGPP run 8115.5, a factor of 1.7
  // (medians 3186.4 and 9168.0). Asked: 1.25.
  const double on = median_best_z("pgpp", {"danger_shadow=on"});
  const double off = median_best_z("pgpp", {});
  CAPTURE(on);
  CAPTURE(off);
  CHECK(1.25 * on < off);
}

TEST_CASE("strategy medians: multi_objective lowers MSPGPP's median Z") {
  // Off, candidates are ranked by length. Measured: worst MSPGPP run 1150.8, best MSPGPP -
  // multi_objective run 2732.6, a factor of 2.4 (medians 1139.7 and 3349.7). Asked: 1.5.
  const double on = median_best_z("mspgpp", {});
  const double off = median_best_z("mspgpp", {"multi_objective=off"});
  CAPTURE(on);
  CAPTURE(off);
  CHECK(1.5 * on < off);
}

TEST_CASE("strategy medians: multi_objective lowers PGPP's median Z") {
  // Measured: worst PGPP + multi_objective run 7367.1, best PGPP run 8115.5, a factor of 1.1
  // (medians 7146.9 and 9168.0): a smaller effect, so only the direction is asked.
  const double on = median_best_z("pgpp", {"multi_objective=on"});
  const double off = median_best_z("pgpp", {});
  CAPTURE(on);
  CAPTURE(off);
  CHECK(on < off);
}
