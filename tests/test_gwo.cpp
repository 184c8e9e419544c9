// The Grey Wolf Optimizer seeder (plugins/gwo/). The conformance suite covers the seeder contract;
// these cases cover what is particular to GWO: the pack improves, stays in its region and moves
// at most max_step per coordinate and iteration, and the leaders are ranked as documented.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

#include "binomial_bound.hpp"
#include "gwo/gwo_seeder.hpp"
#include "gwo/leaders.hpp"
#include "gwo/wolf_pack.hpp"
#include "scenario_fixtures.hpp"

using namespace sprout;
using namespace sprout::gwo;

namespace {

using test::paper_problem;

// Every pack a run starts an iteration with.
std::vector<std::vector<Position>> observed_packs(const Problem& problem, GwoParams params,
                                                  std::uint64_t seed, std::size_t iterations) {
  std::vector<std::vector<Position>> packs;
  const GwoSeeder seeder(
      params, [&](std::size_t, const std::vector<Position>& pack) { packs.push_back(pack); });
  seeder.seed(problem, SeedRequest{seed, Budget{iterations, 0, 0}, 5});
  return packs;
}

}  // namespace

TEST_CASE("gwo: the pack improves over iterations on paper") {
  // Some runs stall because their three leaders start on opposite sides of the threats and the
  // pack, drawn to their mean, lands among the threats (GWO's weakness, not a bug): hence not
  // all. Model: each seed's run ends 3 % below the best of its first pack independently, at a rate
  // p measured by hand (SPROUT_MEASURE_SEEDS=200 build/bin/sprout_tests -tc="gwo: the pack*"):
  // 101 of 200, p = 0.5 (seeds 1-10 happen to give 7). The floor is the count 10 runs at p fall
  // below with probability <= 1e-3: 1. A pack that never improves gives 0.
  constexpr double kImprovedRate = 0.5;
  const char* measure = std::getenv("SPROUT_MEASURE_SEEDS");
  const std::uint64_t seeds = measure ? std::strtoull(measure, nullptr, 10) : 10;
  const Problem problem = paper_problem();
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    CAPTURE(seed);
    const SeedResult r =
        GwoSeeder(GwoParams{}).seed(problem, SeedRequest{seed, Budget{50, 0, 0}, 5});
    REQUIRE(r.found());
    std::size_t first = 0;
    while (!std::isfinite(r.history[first])) ++first;
    CHECK(first < 10);
    if (r.history.back() < 0.97 * r.history[first]) ++improved;
  }
  MESSAGE(improved << " of " << seeds << " runs improved by 3 %");
  if (measure) return;  // a measurement: the count above is its result
  // P(X = 0) = 2^-10 = 9.8e-4 <= 1e-3 < P(X <= 1) = 11 / 1024.
  REQUIRE(test::binomial_floor(10, kImprovedRate, 1e-3) == 1);
  CHECK(improved >= test::binomial_floor(10, kImprovedRate, 1e-3));
}

TEST_CASE("gwo: every wolf scores once per iteration") {
  const Problem problem = paper_problem();
  const SeedResult r =
      GwoSeeder(GwoParams{7, 30}).seed(problem, SeedRequest{3, Budget{12, 0, 0}, 5});
  CHECK(r.iterations == 12);
  CHECK(r.evaluations == 7 * 12);
}

TEST_CASE("gwo: positions stay in the box and the altitude band") {
  const Problem problem = paper_problem();
  const Scenario& s = problem.scenario();
  const Region region = search_region(s);
  // The paper's band [100, 400] inside the box's z [0, 400].
  CHECK(region.min.z() == 100);
  CHECK(region.max.z() == 400);
  CHECK(region.min.head<2>() == s.bounds.min.head<2>());
  CHECK(region.max.head<2>() == s.bounds.max.head<2>());
  // Unlimited steps push wolves hardest against the walls.
  for (const double max_step : {30.0, 0.0}) {
    CAPTURE(max_step);
    const auto packs = observed_packs(problem, GwoParams{20, max_step}, 11, 50);
    REQUIRE(packs.size() == 50);
    for (const auto& pack : packs) {
      REQUIRE(pack.size() == 20);
      for (const auto& wolf : pack) {
        REQUIRE(wolf.size() == problem.spline.control_points - 2);
        for (const Vec3& p : wolf) {
          CHECK(region.contains(p));
          CHECK(s.bounds.contains(p));
        }
      }
    }
  }
}

TEST_CASE("gwo: no coordinate moves more than max_step in one iteration") {
  const Problem problem = paper_problem();
  for (const double max_step : {30.0, 5.0}) {
    CAPTURE(max_step);
    const auto packs = observed_packs(problem, GwoParams{20, max_step}, 5, 30);
    double largest = 0;
    for (std::size_t t = 1; t < packs.size(); ++t) {
      for (std::size_t w = 0; w < packs[t].size(); ++w) {
        for (std::size_t i = 0; i < packs[t][w].size(); ++i) {
          const Vec3 move = packs[t][w][i] - packs[t - 1][w][i];
          largest = std::max(largest, move.cwiseAbs().maxCoeff());
        }
      }
    }
    CHECK(largest <= max_step + 1e-9);
    CHECK(largest > 0.5 * max_step);  // the clamp binds: early GWO moves are long
  }

  // With a = 0 a wolf heads straight for the mean of its leaders, here 500 m away on every axis:
  // the clamp leaves exactly max_step of it.
  const Region region{Vec3(0, 0, 0), Vec3(1000, 1000, 1000)};
  const Position wolf{Vec3(100, 100, 100)};
  const Position leader{Vec3(600, 600, 600)};
  Rng rng(1);
  const Position moved = move_wolf(wolf, leader, leader, leader, 0.0, 30, region, rng);
  CHECK((moved[0] - Vec3(130, 130, 130)).norm() < 1e-9);
  const Position free_move = move_wolf(wolf, leader, leader, leader, 0.0, 0, region, rng);
  CHECK((free_move[0] - leader[0]).norm() < 1e-9);
}

TEST_CASE("gwo: moves and the first pack are clamped to the region") {
  const Region region{Vec3(0, 0, 100), Vec3(50, 50, 200)};
  const Position wolf{Vec3(40, 10, 190)};
  const Position far{Vec3(1000, -1000, 1000)};
  Rng rng(2);
  const Position moved = move_wolf(wolf, far, far, far, 0.0, 0, region, rng);
  CHECK((moved[0] - Vec3(50, 0, 200)).norm() < 1e-9);

  const Scenario s = test::small_scenario();
  const Region small = search_region(s);
  Rng init_rng(3);
  const auto pack = initial_pack(s, small, 10, 20, init_rng);
  REQUIRE(pack.size() == 20);
  for (const auto& w : pack) {
    for (const Vec3& p : w) CHECK(small.contains(p));
  }
  // Even wolves bulge to the left of the line (+y here, the line runs along +x at y = 3), odd ones
  // to the right. The first wolf of each side may bulge less than its jitter, so it is left out.
  for (std::size_t w = 2; w < pack.size(); ++w) {
    CAPTURE(w);
    CHECK((pack[w][4].y() > 3) == (w % 2 == 0));
  }
}

TEST_CASE("gwo: leaders are feasible by Z first, then infeasible by penalty") {
  auto at = [](double x) { return Position{Vec3(x, 0, 0)}; };
  Leaders leaders;
  leaders.consider(at(1), Fitness{false, 5.0});
  CHECK(leaders.count() == 1);
  CHECK(leaders.leader(2) == at(1));  // beta and delta stand in with the only one known
  leaders.consider(at(2), Fitness{false, 2.0});
  leaders.consider(at(3), Fitness{true, 900.0});
  leaders.consider(at(4), Fitness{false, 0.5});
  CHECK(leaders.leader(0) == at(3));
  CHECK(leaders.leader(1) == at(4));
  CHECK(leaders.leader(2) == at(2));
  leaders.consider(at(5), Fitness{true, 800.0});
  CHECK(leaders.leader(0) == at(5));
  CHECK(leaders.leader(1) == at(3));
  CHECK(leaders.leader(2) == at(4));
  leaders.consider(at(6), Fitness{false, 0.9});  // worse than delta: ignored
  CHECK(leaders.leader(2) == at(4));
  CHECK(leaders.fitness(0).value == 800.0);
  CHECK(better(Fitness{true, 1e9}, Fitness{false, 0}));
  CHECK_FALSE(better(Fitness{false, 0}, Fitness{true, 1e9}));
}
