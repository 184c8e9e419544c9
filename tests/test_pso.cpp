// The particle-swarm seeder (plugins/pso): its mechanics, its options and that the swarm learns.
// The seeder conformance suite covers what every seeder must do.
#include <doctest/doctest.h>

#include "pso/swarm.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/pipeline/initial_detours.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

using namespace sprout;

namespace {

using test::paper_problem;

SeedResult run_pso(const Problem& problem, std::uint64_t seed, std::size_t iterations,
                   const std::vector<std::string>& settings = {}) {
  const SeederRegistry registry = builtin_seeder_registry();
  OptionValues options = registry.default_options("pso");
  for (const auto& s : settings) options.assign(s);
  return registry.create("pso", options)
      ->seed(problem, SeedRequest{seed, Budget{iterations, 0, 0}, 5});
}

bool inside(const std::vector<double>& x, const pso::Swarm& swarm) {
  for (std::size_t d = 0; d < x.size(); ++d) {
    if (x[d] < swarm.lower()[d] || x[d] > swarm.upper()[d]) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("pso: the defaults are the paper's settings") {
  const OptionValues o = builtin_seeder_registry().default_options("pso");
  CHECK(o.integer("swarm") == 500);
  CHECK(o.real("inertia") == 1.0);
  CHECK(o.real("damping") == 0.98);
  CHECK(o.real("c1") == 1.5);
  CHECK(o.real("c2") == 1.5);
  CHECK(o.real("velocity_clamp") == 0.1);
}

TEST_CASE("pso: options are range-checked") {
  OptionValues o = builtin_seeder_registry().default_options("pso");
  CHECK_THROWS_WITH_AS(o.assign("swarm=1"), doctest::Contains("must be in"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("swarm=2.5"), doctest::Contains("whole number"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("damping=1.5"), doctest::Contains("must be in"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("c1=-1"), doctest::Contains("must be in"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("velocity_clamp=0"), doctest::Contains("must be in"), InputError);
  CHECK_THROWS_WITH_AS(o.assign("swarn=10"), doctest::Contains("did you mean 'swarm'"), InputError);
  o.assign("swarm=2");
  CHECK(o.integer("swarm") == 2);
}

TEST_CASE("pso: one iteration scores the whole swarm once") {
  const SeedResult r = run_pso(paper_problem(), 1, 4, {"swarm=10"});
  CHECK(r.iterations == 4);
  CHECK(r.evaluations == 40);
}

TEST_CASE("pso: the swarm improves on the paper scenario") {
  const Problem problem = paper_problem();
  const SeedResult r = run_pso(problem, 11, 30);
  REQUIRE(r.history.size() == 30);
  REQUIRE(r.found());
  // The best after 30 swarm updates is strictly better than after 3: the swarm learns, it does
  // not just keep a lucky initial particle.
  CHECK(r.history[29] < r.history[2]);
  // The run of 30 iterations continues the run of 3 (the same seed, the same first iterations).
  const SeedResult early = run_pso(problem, 11, 3);
  CHECK(early.history == std::vector<double>(r.history.begin(), r.history.begin() + 3));
}

TEST_CASE("pso: positions stay inside the box") {
  const Problem problem = paper_problem();
  const FlatObjective flat(problem.objective, problem.spline.control_points);
  Rng rng(5);
  // Wide initial noise and the largest allowed steps push particles into the walls.
  pso::Swarm swarm(initial_detours(flat, 50, 0.5, rng), flat.lower_bounds(), flat.upper_bounds(),
                   std::vector<double>(flat.dimension(), 1000.0));
  for (std::size_t i = 0; i < swarm.size(); ++i) {
    CHECK(inside(swarm.particle(i).position, swarm));
    swarm.score(i, pso::Fitness{false, static_cast<double>(i)});
  }
  for (int step = 0; step < 20; ++step) {
    swarm.move(pso::Motion{1.0, 2.0, 2.0}, rng);
    for (std::size_t i = 0; i < swarm.size(); ++i) {
      const pso::Particle& p = swarm.particle(i);
      CHECK(inside(p.position, swarm));
      // A coordinate that stands on a wall has stopped there.
      for (std::size_t d = 0; d < p.position.size(); ++d) {
        if (p.position[d] == swarm.lower()[d] || p.position[d] == swarm.upper()[d]) {
          CHECK(p.velocity[d] == 0.0);
        }
      }
      swarm.score(i, pso::Fitness{false, 1000.0 + step});
    }
  }
  // And the seeder's candidates keep their control points in the box.
  const Scenario& s = problem.scenario();
  for (const auto& c : run_pso(problem, 3, 5, {"velocity_clamp=1"}).candidates) {
    for (const Vec3& p : c.control_points) CHECK(s.bounds.contains(p));
  }
}

TEST_CASE("pso: feasible particles outrank infeasible ones, then Z or penalty orders them") {
  using pso::Fitness;
  CHECK(Fitness{true, 5000}.better_than(Fitness{false, 0.1}));
  CHECK_FALSE(Fitness{false, 0.1}.better_than(Fitness{true, 5000}));
  CHECK(Fitness{true, 1000}.better_than(Fitness{true, 1001}));
  CHECK(Fitness{false, 2}.better_than(Fitness{false, 3}));
  CHECK(Fitness{false, 3}.better_than(Fitness{}));

  // The swarm's best follows the best personal best, whatever the order of scoring.
  pso::Swarm swarm({{0.0}, {1.0}, {2.0}}, {-10.0}, {10.0}, {1.0});
  swarm.score(0, Fitness{false, 4});
  swarm.score(1, Fitness{true, 900});
  swarm.score(2, Fitness{false, 1});
  CHECK(swarm.best().feasible);
  CHECK(swarm.best().value == 900);
  // A worse score later keeps the personal best.
  swarm.score(1, Fitness{false, 0.5});
  CHECK(swarm.particle(1).best.value == 900);
}
