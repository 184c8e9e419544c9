// sprout inside pagmo2 (docs/pagmo.md): the path problem as a pagmo problem, MSPGPP as a pagmo
// algorithm chained with sprout's SLSQP refiner and pagmo's CMA-ES, and an archipelago with an
// MSPGPP island beside a CMA-ES island. Built as build/bin/example_pagmo_chain when pagmo2 is
// found; the test suite runs it.
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/archipelago.hpp>
#include <pagmo/islands/thread_island.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/topologies/ring.hpp>

#include <iostream>
#include <memory>

#include "sprout/io/scenario_io.hpp"
#include "sprout/pagmo/mspgpp_algorithm.hpp"
#include "sprout/pagmo/path_problem.hpp"
#include "sprout/pagmo/refine_algorithm.hpp"

using sprout::pagmo_adapter::MspgppAlgorithm;
using sprout::pagmo_adapter::PathProblem;
using sprout::pagmo_adapter::RefineAlgorithm;

int main() {
  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  // 20 control points (54 variables): MSPGPP's grown paths hug the threats' hard radii, and a
  // coarser B-spline (the default 12) cuts into them for four candidates in five.
  const sprout::Problem problem{std::make_shared<const sprout::Objective>(scenario),
                                sprout::SplineSpec{20, 3}};

  // The penalty form: exact Z when feasible, above every feasible Z otherwise.
  const pagmo::problem prob{PathProblem(problem)};
  std::cout << prob.get_name() << ": " << prob.get_nx() << " variables, thread safety "
            << prob.get_thread_safety() << ", feasible Z below "
            << prob.extract<PathProblem>()->model().total_bound() << "\n";

  // 20 random individuals (pagmo's uniform draw, seed 1), then MSPGPP's 5 candidates in place of
  // the worst, then sprout's SLSQP on the best 3, then 50 generations of pagmo's CMA-ES. A score
  // above the problem's bound on feasible Z means that no individual is feasible yet.
  pagmo::population pop(prob, 20, 1u);
  std::cout << "uniform start:  best score " << pop.champion_f()[0] << "\n";
  pop = pagmo::algorithm(MspgppAlgorithm(200, 5, 1)).evolve(pop);
  std::cout << "after MSPGPP:   best score " << pop.champion_f()[0] << "\n";
  pop = pagmo::algorithm(RefineAlgorithm("nlopt:LD_SLSQP", 3)).evolve(pop);
  std::cout << "after SLSQP:    best Z " << pop.champion_f()[0] << "\n";
  const pagmo::cmaes cmaes(50, -1, -1, -1, -1, /*sigma0=*/0.01, 0, 0, false, /*force_bounds=*/true,
                           2u);
  pop = pagmo::algorithm(cmaes).evolve(pop);
  std::cout << "after CMA-ES:   best Z " << pop.champion_f()[0] << "\n";

  // Two islands in threads: MSPGPP's seeds migrate to the CMA-ES island, which refines them.
  pagmo::archipelago archi{pagmo::topology{pagmo::ring{}}};  // islands exchange their best
  archi.push_back(pagmo::thread_island{}, pagmo::algorithm(MspgppAlgorithm(50, 3, 7)), prob, 10,
                  3u);
  archi.push_back(pagmo::thread_island{}, pagmo::algorithm(cmaes), prob, 10, 4u);
  // One generation of both islands at a time: an island's migrants are those of the neighbour's
  // finished evolve(), so waiting in between makes the exchange (and the result) deterministic.
  for (int round = 0; round < 3; ++round) {
    archi.evolve(1);
    archi.wait_check();
  }
  for (const auto& f : archi.get_champions_f()) std::cout << "island champion " << f[0] << "\n";
  return 0;
}
