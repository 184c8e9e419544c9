// MSPGPP and sprout's refiners as pagmo UDAs: seeding a population, chaining with pagmo's
// algorithms, islands of an archipelago, and pagmo's constrained algorithms on the constrained
// form.
#include <doctest/doctest.h>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/archipelago.hpp>
#include <pagmo/islands/thread_island.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problems/rosenbrock.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include "pagmo_fixtures.hpp"
#include "spec_tolerance.hpp"
#include "sprout/pagmo/mspgpp_algorithm.hpp"
#include "sprout/pagmo/refine_algorithm.hpp"

using namespace sprout;
using namespace sprout::pagmo_adapter;

namespace {

// A population of `size` copies of the straight start-target line, which runs deep through a
// threat of `paper`: whatever MSPGPP grows around the threats is better, so it must enter.
pagmo::population straight_population(Form form, std::size_t size) {
  const PathProblem udp(test::paper_problem(), form);
  pagmo::population pop(pagmo::problem(udp), 0, 1u);
  for (std::size_t i = 0; i < size; ++i) pop.push_back(test::straight_vector(udp));
  return pop;
}

bool exactly_feasible(const pagmo::population& pop, const pagmo::vector_double& x) {
  const auto* udp = pop.get_problem().extract<PathProblem>();
  return udp->model().objective().evaluate(udp->model().path(x.data())).feasible;
}

}  // namespace

TEST_CASE("pagmo algorithms: MSPGPP seeds a population with its candidates") {
  const pagmo::population pop = straight_population(Form::penalty, 6);
  const auto before = pop.get_problem().get_fevals();
  pagmo::algorithm algo(MspgppAlgorithm(30, 3, 5));
  const pagmo::population after = algo.evolve(pop);
  CHECK(after.size() == pop.size());
  const auto* uda = algo.extract<MspgppAlgorithm>();
  CHECK(uda->last_entered() == 3);
  CHECK(uda->last_evaluations() >= 30);
  CHECK(after.get_problem().get_fevals() - before == 3);  // each candidate scored once in pagmo
  CHECK(after.champion_f()[0] < pop.champion_f()[0]);
  // Three members were replaced, three straight lines stay.
  std::size_t straight = 0;
  for (const auto& x : after.get_x()) straight += x == pop.get_x()[0];
  CHECK(straight == 3);

  // Deterministic: the same seed gives the same population; the next call another.
  const pagmo::population again = pagmo::algorithm(MspgppAlgorithm(30, 3, 5)).evolve(pop);
  CHECK(again.get_x() == after.get_x());
  const pagmo::population second = algo.evolve(pop);  // call 2 of the same object: seed 6
  CHECK(second.get_x() != after.get_x());
}

TEST_CASE("pagmo algorithms: MSPGPP and the refiner refuse a problem that is not sprout's") {
  pagmo::population pop(pagmo::problem(pagmo::rosenbrock(4)), 6, 1);
  CHECK_THROWS_AS(pagmo::algorithm(MspgppAlgorithm(5)).evolve(pop), std::invalid_argument);
  CHECK_THROWS_AS(pagmo::algorithm(RefineAlgorithm()).evolve(pop), std::invalid_argument);
}

TEST_CASE("pagmo algorithms: MSPGPP, then sprout's SLSQP, then CMA-ES and compass search") {
  pagmo::population pop = straight_population(Form::penalty, 10);
  pop = pagmo::algorithm(MspgppAlgorithm(30, 5, 2)).evolve(pop);
  // SLSQP turns MSPGPP's candidates into feasible B-splines and shortens them (the chain of
  // `sprout plan`).
  pop = pagmo::algorithm(RefineAlgorithm("nlopt", 3)).evolve(pop);
  const auto best = pop.best_idx();
  REQUIRE(exactly_feasible(pop, pop.get_x()[best]));
  const double refined = pop.get_f()[best][0];
  CHECK(refined < pop.get_problem().extract<PathProblem>()->model().total_bound());
  // pagmo's own algorithms continue from there and never lose the best.
  pop = pagmo::algorithm(pagmo::cmaes(10, -1, -1, -1, -1, 0.01, 0, 0, false, true, 3)).evolve(pop);
  CHECK(pop.champion_f()[0] <= refined);
  pop = pagmo::algorithm(pagmo::compass_search(200, 0.01, 1e-4)).evolve(pop);
  CHECK(pop.champion_f()[0] <= refined);
  CHECK(exactly_feasible(pop, pop.champion_x()));
}

TEST_CASE("pagmo algorithms: an archipelago with an MSPGPP island and a CMA-ES island") {
  pagmo::archipelago archi;
  const pagmo::population start = straight_population(Form::penalty, 8);
  archi.push_back(pagmo::thread_island{}, pagmo::algorithm(MspgppAlgorithm(20, 3, 1)), start);
  archi.push_back(pagmo::thread_island{},
                  pagmo::algorithm(pagmo::cmaes(5, -1, -1, -1, -1, 0.05, 0, 0, false, true, 2)),
                  start);
  for (int round = 0; round < 2; ++round) {
    archi.evolve(1);
    archi.wait_check();  // rethrows anything an island threw
  }
  for (const auto& island : archi) {
    const pagmo::population pop = island.get_population();
    CHECK(pop.size() == 8);
    CHECK(pop.get_problem().get_fevals() > start.get_problem().get_fevals());
    CHECK(pop.champion_f()[0] < start.champion_f()[0]);
  }
}

TEST_CASE("pagmo algorithms: pagmo's GACO on the constrained form reaches g <= 0") {
  const PathProblem udp(test::paper_problem(), Form::constrained);
  pagmo::population pop(pagmo::problem(udp), 0, 1u);
  for (const auto& x : test::feasible_vectors(udp)) pop.push_back(x);
  for (const auto& x : test::uniform_vectors(udp, 7, 2)) pop.push_back(x);
  pop = pagmo::algorithm(pagmo::gaco(10, 10, 1.0, 0, 0.01, 1, 7, 100000, 100000, 0, false, 5))
            .evolve(pop);
  const pagmo::problem& p = pop.get_problem();
  const auto i = pop.best_idx();
  CHECK(p.feasibility_f(pop.get_f()[i]));
  const Evaluation e = udp.model().objective().evaluate(udp.model().path(pop.get_x()[i].data()));
  CHECK(e.feasible);
  CHECK(pop.get_f()[i][0] == test::spec_exact(e.total));
}

TEST_CASE("pagmo algorithms: MSPGPP seeds a multi-objective population") {
  const pagmo::population pop = straight_population(Form::multi_objective_penalty, 8);
  pagmo::algorithm algo(MspgppAlgorithm(20, 3, 4));
  const pagmo::population after = algo.evolve(pop);
  CHECK(algo.extract<MspgppAlgorithm>()->last_entered() == 3);
  // Each newcomer dominates the straight line it replaced.
  std::size_t dominating = 0;
  for (const auto& f : after.get_f()) dominating += pagmo::pareto_dominance(f, pop.get_f()[0]);
  CHECK(dominating == 3);
}
