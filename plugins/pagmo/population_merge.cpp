#include "sprout/pagmo/population_merge.hpp"

#include <pagmo/problem.hpp>
#include <pagmo/utils/constrained.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <algorithm>

namespace sprout::pagmo_adapter {

std::vector<pagmo::pop_size_t> best_first(const pagmo::problem& problem,
                                          const std::vector<pagmo::vector_double>& fitnesses) {
  if (fitnesses.empty()) return {};
  const auto nobj = problem.get_nobj();
  if (nobj == 1)
    return pagmo::sort_population_con(fitnesses, problem.get_nec(), problem.get_c_tol());
  // Several objectives: feasible members first, each group by non-dominated rank and crowding.
  std::vector<pagmo::pop_size_t> feasible, infeasible;
  for (pagmo::pop_size_t i = 0; i < fitnesses.size(); ++i) {
    (problem.feasibility_f(fitnesses[i]) ? feasible : infeasible).push_back(i);
  }
  std::vector<pagmo::pop_size_t> order;
  for (const auto* group : {&feasible, &infeasible}) {
    if (group->empty()) continue;
    std::vector<pagmo::vector_double> objectives;
    for (auto i : *group) {
      objectives.emplace_back(fitnesses[i].begin(), fitnesses[i].begin() + nobj);
    }
    const auto ranked = group->size() == 1 ? std::vector<pagmo::pop_size_t>{0}
                                           : pagmo::sort_population_mo(objectives);
    for (auto r : ranked) order.push_back((*group)[r]);
  }
  return order;
}

std::size_t merge_into(pagmo::population& pop, const std::vector<pagmo::vector_double>& xs,
                       const std::vector<pagmo::vector_double>& fs) {
  if (pop.size() == 0) {
    for (std::size_t i = 0; i < xs.size(); ++i) pop.push_back(xs[i], fs[i]);
    return xs.size();
  }
  std::vector<pagmo::vector_double> all = pop.get_f();
  const std::size_t n = all.size();
  all.insert(all.end(), fs.begin(), fs.end());
  const auto order = best_first(pop.get_problem(), all);
  std::vector<bool> kept(all.size(), false);
  for (std::size_t r = 0; r < n; ++r) kept[order[r]] = true;
  std::vector<std::size_t> free_slots;
  for (std::size_t i = 0; i < n; ++i) {
    if (!kept[i]) free_slots.push_back(i);
  }
  std::size_t entered = 0;
  for (std::size_t j = 0; j < xs.size(); ++j) {
    if (!kept[n + j]) continue;
    pop.set_xf(free_slots[entered++], xs[j], fs[j]);
  }
  return entered;
}

}  // namespace sprout::pagmo_adapter
