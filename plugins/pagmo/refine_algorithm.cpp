#include "sprout/pagmo/refine_algorithm.hpp"

#include <pagmo/problem.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "sprout/pagmo/path_problem.hpp"
#include "sprout/pagmo/population_merge.hpp"
#include "sprout/refine/builtin_refiners.hpp"

namespace sprout::pagmo_adapter {

RefineAlgorithm::RefineAlgorithm() : RefineAlgorithm("nlopt:LD_SLSQP") {}

RefineAlgorithm::RefineAlgorithm(const std::string& refiner, std::size_t individuals,
                                 RefineBudget budget)
    : name_(refiner == "nlopt" ? "nlopt:LD_SLSQP" : refiner),
      individuals_(std::max<std::size_t>(1, individuals)),
      budget_(budget) {
  const RefinerRegistry registry = builtin_refiner_registry();
  refiner_ = registry.create(name_, registry.default_options(name_));
}

pagmo::population RefineAlgorithm::evolve(pagmo::population pop) const {
  const auto* udp = pop.get_problem().extract<PathProblem>();
  if (!udp) {
    throw std::invalid_argument(get_name() + " works on sprout's PathProblem only, not on '" +
                                pop.get_problem().get_name() + "'");
  }
  const Problem& problem = udp->model().problem();
  const auto order = best_first(pop.get_problem(), pop.get_f());
  const auto& lo = udp->model().lower();
  const auto& hi = udp->model().upper();
  for (std::size_t r = 0; r < std::min(individuals_, order.size()); ++r) {
    const auto i = order[r];
    Candidate seed;
    seed.control_points = udp->control_points(pop.get_x()[i]);
    seed.path = udp->model().path(pop.get_x()[i].data());
    seed.evaluation = problem.objective->evaluate(seed.path);
    // One candidate per call, so that the result maps back to its individual.
    const RefineResult refined = refiner_->refine(problem, {seed}, budget_);
    if (refined.reports.empty() || !refined.reports.front().accepted) continue;
    pagmo::vector_double x = udp->to_x(refined.candidates.front().control_points);
    bool inside = true;
    for (std::size_t k = 0; k < x.size(); ++k) inside = inside && x[k] >= lo[k] && x[k] <= hi[k];
    if (!inside) continue;  // a refiner works in the same box; kept as a guard for pagmo's sake
    const pagmo::vector_double f = pop.get_problem().fitness(x);
    pop.set_xf(i, x, f);
  }
  return pop;
}

std::string RefineAlgorithm::get_extra_info() const {
  std::ostringstream s;
  s << "\tRefines the best " << individuals_ << " individual(s), " << budget_.evaluations
    << " evaluations each\n";
  return s.str();
}

}  // namespace sprout::pagmo_adapter
