// A program built against the installed sprout::pagmo only (with pagmo2): docs/pagmo.md's path
// problem as a pagmo problem, evolved by pagmo's CMA-ES, and MSPGPP as a pagmo algorithm.
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/pagmo/mspgpp_algorithm.hpp"
#include "sprout/pagmo/path_problem.hpp"

int main() {
  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  sprout::Problem problem{std::make_shared<const sprout::Objective>(scenario),
                          sprout::SplineSpec{}};
  pagmo::problem prob{sprout::pagmo_adapter::PathProblem(problem)};  // the penalty form
  pagmo::population pop(prob, 20, 1u);
  const double first = pop.champion_f()[0];
  pop = pagmo::algorithm(sprout::pagmo_adapter::MspgppAlgorithm(40, 3, 1)).evolve(pop);
  pop = pagmo::algorithm(pagmo::cmaes(30, -1, -1, -1, -1, 0.1, 0, 0, false, true, 1u)).evolve(pop);
  const double best = pop.champion_f()[0];
  std::printf("MSPGPP then pagmo::cmaes on sprout's path problem (%zu variables): %.2f -> %.2f\n",
              static_cast<std::size_t>(prob.get_nx()), first, best);
  if (!std::isfinite(best) || best > first) return 1;
  std::printf("consumer_pagmo: OK\n");
  return 0;
}
