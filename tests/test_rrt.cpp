// The RRT seeder (paper §IV-B's comparison planner): one tree build per iteration.
#include <doctest/doctest.h>

#include "seed_fixtures.hpp"

#include <cmath>
#include <numbers>

#include "rrt/rrt_seeder.hpp"
#include "rrt/rrt_tree.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/objective/feasibility.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/obstacle_model.hpp"
#include "sprout/pipeline/seed_recorder.hpp"
#include "sprout/pipeline/smoothed_offer.hpp"

using namespace sprout;
using namespace sprout::rrt;
using sprout::ObstacleModel;

namespace {

constexpr int kSeeds = 10;

// An edge the exact model accepts: no waypoint out of the box or band, no check node in a hard
// radius or below terrain + R_u.
bool edge_feasible(const Scenario& s, const Vec3& a, const Vec3& b) {
  return assess_safety(s, Waypoints{a, b}, false).feasible;
}

}  // namespace

TEST_CASE("rrt: every tree edge is clear and at most one step long") {
  const auto s = test::paper();
  const ObstacleModel obstacles(*s, true);
  const RrtParams params = with_derived_step({}, *s);  // the paper's 25 m
  for (int seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    Rng rng(static_cast<std::uint64_t>(seed));
    const RrtTree tree = build_tree(*s, obstacles, params, rng);
    REQUIRE(tree.nodes.size() == tree.parent.size());
    CHECK(tree.nodes.front() == s->start);
    CHECK(tree.samples <= params.max_samples);
    for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
      CAPTURE(i);
      const Vec3& a = tree.nodes[tree.parent[i]];
      const Vec3& b = tree.nodes[i];
      REQUIRE(tree.parent[i] < i);
      CHECK((b - a).norm() <= params.step + 1e-9);
      CHECK(obstacles.segment_clear(a, b));
      CHECK(edge_feasible(*s, a, b));
    }
  }
}

TEST_CASE("rrt: the raw path runs start to target along tree edges of at most one step") {
  const auto s = test::paper();
  const ObstacleModel obstacles(*s, true);
  const RrtParams params = with_derived_step({}, *s);  // the paper's 25 m
  int reached = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    Rng rng(static_cast<std::uint64_t>(seed));
    const RrtTree tree = build_tree(*s, obstacles, params, rng);
    if (!tree.path) continue;
    ++reached;
    const Waypoints& path = *tree.path;
    REQUIRE(path.size() >= 2);
    CHECK(path.front() == s->start);
    CHECK(path.back() == s->target);
    for (std::size_t i = 1; i < path.size(); ++i) {
      CHECK((path[i] - path[i - 1]).norm() <= params.step + 1e-9);
      CHECK((path[i] - path[i - 1]).norm() > 0);
      CHECK(edge_feasible(*s, path[i - 1], path[i]));
    }
  }
  // 5000 samples are plenty for the paper's four spheres: every seed should get through.
  CHECK(reached == kSeeds);
}

TEST_CASE("rrt: a walled-in target gives no path after exactly max_samples samples") {
  const Scenario s = test::walled_in_scenario();
  const ObstacleModel obstacles(s, true);
  for (const std::size_t limit : {std::size_t{1}, std::size_t{300}, RrtParams{}.max_samples}) {
    CAPTURE(limit);
    RrtParams params;
    params.max_samples = limit;
    Rng rng(3);
    const RrtTree tree = build_tree(s, obstacles, params, rng);
    CHECK_FALSE(tree.path);
    CHECK(tree.samples == limit);
    CHECK(tree.nodes.size() <= limit + 1);
  }
}

TEST_CASE("rrt: a target within one clear step connects without sampling") {
  const Scenario s = test::small_scenario();  // start and target 40 m apart, no threats
  const ObstacleModel obstacles(s, true);
  RrtParams params;
  params.step = 50;
  Rng rng(1);
  const RrtTree tree = build_tree(s, obstacles, params, rng);
  REQUIRE(tree.path);
  CHECK(tree.samples == 0);
  CHECK(*tree.path == Waypoints{s.start, s.target});
}

TEST_CASE("rrt: the same generator state builds the same tree, another seed another") {
  const auto s = test::paper();
  const ObstacleModel obstacles(*s, true);
  Rng a(11), b(11), c(12);
  const RrtTree ta = build_tree(*s, obstacles, RrtParams{}, a);
  const RrtTree tb = build_tree(*s, obstacles, RrtParams{}, b);
  const RrtTree tc = build_tree(*s, obstacles, RrtParams{}, c);
  CHECK(ta.nodes == tb.nodes);
  CHECK(ta.parent == tb.parent);
  CHECK(ta.nodes != tc.nodes);
}

TEST_CASE("rrt: one iteration is one tree build, its path smoothed, raw only when no try is") {
  const auto s = test::paper();
  const Problem problem{std::make_shared<const Objective>(s), SplineSpec{}};
  std::size_t smoothed = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    CAPTURE(seed);
    const SeedRequest request{seed, Budget{1, 0, 0}, 5};
    const SeedResult r = RrtSeeder().seed(problem, request);
    CHECK(r.iterations == 1);
    // The seeder splits one stream per build from the request seed: rebuild the first tree by
    // hand, and smooth it as the seeder should.
    Rng rng(seed);
    Rng tree_rng = rng.split();
    const RrtTree tree = build_tree(*s, ObstacleModel(*s, true), RrtParams{}, tree_rng);
    REQUIRE(tree.path);
    SeedRecorder by_hand(problem, request);
    const double z = offer_smoothed(by_hand, *tree.path);
    if (std::isfinite(z)) {
      ++smoothed;
      REQUIRE(r.found());
      CHECK(r.candidates.front().control_points.size() == SplineSpec{}.control_points);
      CHECK(r.candidates.front().evaluation.total == z);
      CHECK(r.evaluations == by_hand.evaluations());
      continue;
    }
    // No smoothed try is feasible: the raw path, carried as the spline that reproduces it.
    const Waypoints raw = resample_by_arc_length(*tree.path, s->evaluation.samples);
    CHECK(r.evaluations > by_hand.evaluations());
    if (r.found()) {
      const double z_raw = problem.objective->evaluate(raw).total;
      CHECK(std::fabs(r.candidates.front().evaluation.total - z_raw) <=
            SeedRecorder::kFitTolerance * z_raw);
    }
  }
  CHECK(smoothed > 0);
}

TEST_CASE("rrt: with smoothing off, the raw path is the candidate (the paper's comparison)") {
  const auto s = test::paper();
  const Problem problem{std::make_shared<const Objective>(s), SplineSpec{}};
  const SeedResult r = RrtSeeder({RrtParams{}, /*smoothing=*/false})
                           .seed(problem, SeedRequest{5, Budget{1, 0, 0}, 5});
  Rng rng(5);
  Rng tree_rng = rng.split();
  const RrtTree tree = build_tree(*s, ObstacleModel(*s, true), RrtParams{}, tree_rng);
  REQUIRE(tree.path);
  const Waypoints raw = resample_by_arc_length(*tree.path, s->evaluation.samples);
  if (r.found()) {
    // Carried as the spline that reproduces it, with more control points than a smoothed one.
    const double z = problem.objective->evaluate(raw).total;
    CHECK(std::fabs(r.candidates.front().evaluation.total - z) <= SeedRecorder::kFitTolerance * z);
    CHECK(r.candidates.front().control_points.size() > SplineSpec{}.control_points);
  } else {
    REQUIRE(r.best_infeasible.size() == 1);
    CHECK(r.best_infeasible.front().path == raw);
  }
}

TEST_CASE("rrt: parameters out of range are refused") {
  const Scenario s = test::small_scenario();
  const ObstacleModel obstacles(s, true);
  Rng rng(1);
  RrtParams p;
  p.step = -1;  // 0 is "derived from the scenario"
  CHECK_THROWS_AS(build_tree(s, obstacles, p, rng), std::invalid_argument);
  p = RrtParams{};
  p.max_samples = 0;
  CHECK_THROWS_AS(build_tree(s, obstacles, p, rng), std::invalid_argument);
  p = RrtParams{};
  p.goal_bias = 1.5;
  CHECK_THROWS_AS(build_tree(s, obstacles, p, rng), std::invalid_argument);
}
