#include "sprout/pagmo/term_bounds.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "sprout/base/input_error.hpp"

namespace sprout::pagmo_adapter {
namespace {

// A term's own bound (CostTerm::feasible_bound). One of weight 0 adds nothing to Z, so it needs
// none; the penalty form ranks every feasible path below every infeasible one through the others.
double bound_of(const Objective::WeightedTerm& t, const Scenario& s) {
  const std::optional<double> bound = t.term->feasible_bound(s);
  if (bound) {
    if (!std::isfinite(*bound) || *bound < 0) {
      throw InputError("seeder", "the cost term '" + t.term->name() +
                                     "' gives a feasible bound that is not a finite number >= 0");
    }
    return *bound;
  }
  if (t.weight == 0) return 0;
  throw InputError("seeder",
                   "pagmo seeders need a bound on every weighted cost term, and the term '" +
                       t.term->name() +
                       "' gives none; give it CostTerm::feasible_bound, set its weight "
                       "to 0, or use one of sprout's own seeders");
}

}  // namespace

std::vector<double> feasible_term_bounds(const Objective& objective,
                                         const std::vector<double>& given) {
  const auto& terms = objective.terms();
  if (!given.empty()) {
    if (given.size() != terms.size()) {
      throw std::invalid_argument("pagmo problem: term_bounds needs one bound per cost term");
    }
    for (double b : given) {
      if (!std::isfinite(b) || b < 0) {
        throw std::invalid_argument("pagmo problem: term bounds must be finite and >= 0");
      }
    }
    return given;
  }
  std::vector<double> bounds;
  for (const auto& t : terms) bounds.push_back(bound_of(t, objective.scenario()));
  return bounds;
}

double feasible_total_bound(const Objective& objective, const std::vector<double>& term_bounds) {
  double total = 0;
  for (std::size_t i = 0; i < term_bounds.size(); ++i) {
    total += objective.terms()[i].weight * term_bounds[i];
  }
  return total;
}

}  // namespace sprout::pagmo_adapter
