#include "sprout/pagmo/pareto_front.hpp"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <algorithm>
#include <chrono>
#include <limits>

#include "sprout/base/input_error.hpp"
#include "sprout/pagmo/initial_population.hpp"
#include "sprout/pagmo/path_problem.hpp"

namespace sprout::pagmo_adapter {
namespace {

constexpr std::size_t kMaxParetoGenerations = 1000000;
constexpr std::size_t kMaxParetoPopulation = 100000;

// The algorithm evolves one generation a call, so that a stop request is heard and progress
// reported between generations. Its random engine lives in the algorithm object and carries on
// from call to call; what a call starts afresh is pagmo's own bookkeeping: NSGA-II's parent
// shuffles restart from the identity, MOEA/D's ideal point from the population. The run is
// therefore another draw of the same algorithm than one call of G generations, as deterministic.
pagmo::algorithm make_algorithm(const ParetoRequest& r) {
  const unsigned seed = pagmo_seed(r.seed, 1);
  const unsigned gen = 1;
  if (r.algorithm == "nsga2") {
    // pagmo's defaults (crossover 0.95, eta_c 10, mutation 0.01, eta_m 50).
    return pagmo::algorithm(pagmo::nsga2(gen, 0.95, 10., 0.01, 50., seed));
  }
  // MOEA/D-DE with weights from a low-discrepancy sequence: the "grid" default fits only
  // population sizes of the form C(H + 3, 3) for four objectives.
  const auto neighbours = std::min<pagmo::population::size_type>(20, r.population - 1);
  return pagmo::algorithm(pagmo::moead(gen, "low discrepancy", "tchebycheff", neighbours, 1.0, 0.5,
                                       20., 0.9, 2, true, seed));
}

bool same_objectives(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::fabs(a[i] - b[i]) > 1e-9 * std::max(1.0, std::fabs(a[i]))) return false;
  }
  return true;
}

// The least weighted sum of the population's feasible members: in the penalty form a feasible
// member's objectives are its exact terms, and an infeasible one's exceed every term's bound.
double best_feasible_z(const pagmo::population& pop, const PathProblem& udp,
                       const std::vector<double>& weights) {
  const std::vector<double>& bounds = udp.model().term_bounds();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : pop.get_f()) {
    double z = 0;
    bool feasible = true;
    for (std::size_t i = 0; i < f.size() && feasible; ++i) {
      feasible = f[i] <= bounds[i];
      z += weights[i] * f[i];
    }
    if (feasible) best = std::min(best, z);
  }
  return best;
}

}  // namespace

void check_pareto_request(const ParetoRequest& r) {
  if (r.algorithm != "nsga2" && r.algorithm != "moead") {
    throw InputError("--algorithm", "must be nsga2 or moead, not '" + r.algorithm + "'");
  }
  if (r.population < 8 || r.population > kMaxParetoPopulation) {
    throw InputError("--population", "must be between 8 and 100000");
  }
  if (r.algorithm == "nsga2" && r.population % 4 != 0) {
    throw InputError("--population", "NSGA-II needs a multiple of 4");
  }
  if (r.generations < 1 || r.generations > kMaxParetoGenerations) {
    throw InputError("--generations", "must be between 1 and 1000000");
  }
}

ParetoResult pareto_front(const Problem& problem, const ParetoRequest& request,
                          RunControl* control) {
  check_pareto_request(request);
  // Every term is an objective of the front, whatever its weight: an unbounded one would let an
  // infeasible path stand beside the feasible ones (term_bounds.hpp).
  for (const auto& t : problem.objective->terms()) {
    if (!t.term->feasible_bound(problem.objective->scenario())) {
      throw InputError("plugin", "a Pareto front needs a bound on every cost term, and the term '" +
                                     t.term->name() + "' gives none (CostTerm::feasible_bound)");
    }
  }
  const auto started = std::chrono::steady_clock::now();
  const PathProblem udp(problem, Form::multi_objective_penalty);
  const pagmo::problem prob{udp};
  pagmo::population pop =
      initial_population(prob, udp, request.population,
                         request.uniform_init ? Start::uniform : Start::detours, request.seed);
  ParetoResult result;
  for (const auto& t : problem.objective->terms()) {
    result.objective_names.push_back(t.term->name());
    result.weights.push_back(t.weight);
  }
  pagmo::algorithm algorithm = make_algorithm(request);
  while (result.generations < request.generations) {
    if (stop_requested(control)) {
      result.interrupted = true;
      break;
    }
    pop = algorithm.evolve(pop);
    ++result.generations;
    if (control) {
      report_stage(control, "pareto", result.generations, request.generations,
                   best_feasible_z(pop, udp, result.weights));
    }
  }
  result.evaluations = pop.get_problem().get_fevals();
  result.population = pop.size();

  // The feasible members, judged by the exact model, then their non-dominated set.
  std::vector<ParetoMember> feasible;
  for (const auto& x : pop.get_x()) {
    ParetoMember m;
    m.control_points = udp.control_points(x);
    m.path = udp.model().path(x.data());
    m.evaluation = problem.objective->evaluate(m.path);
    if (!m.evaluation.feasible) continue;
    for (const auto& t : m.evaluation.terms) m.objectives.push_back(t.value);
    feasible.push_back(std::move(m));
  }
  result.feasible_in_population = feasible.size();
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    bool keep = true;
    for (std::size_t j = 0; j < feasible.size() && keep; ++j) {
      if (j == i) continue;
      if (pagmo::pareto_dominance(feasible[j].objectives, feasible[i].objectives)) keep = false;
      // Of identical members, the first stays.
      if (j < i && same_objectives(feasible[j].objectives, feasible[i].objectives)) keep = false;
    }
    if (keep) result.front.push_back(feasible[i]);
  }
  std::stable_sort(result.front.begin(), result.front.end(),
                   [](const ParetoMember& a, const ParetoMember& b) {
                     return a.objectives[0] < b.objectives[0];
                   });
  if (!result.front.empty()) result.weighted_optimum = weighted_optimum(result, result.weights);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

std::size_t weighted_optimum(const ParetoResult& result, const std::vector<double>& weights) {
  std::size_t best = 0;
  double best_z = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < result.front.size(); ++i) {
    double z = 0;
    for (std::size_t k = 0; k < weights.size(); ++k)
      z += weights[k] * result.front[i].objectives[k];
    if (z < best_z) {
      best_z = z;
      best = i;
    }
  }
  return best;
}

}  // namespace sprout::pagmo_adapter
