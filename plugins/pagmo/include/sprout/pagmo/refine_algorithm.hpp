#pragma once
// One of sprout's refiners (NLopt SLSQP, ..., Ipopt; docs/refinement.md) as a pagmo2 UDA: evolve()
// refines the best individuals of a population of a sprout PathProblem from their control points
// and puts each refined path back in its place when sprout's acceptance keeps it (feasible,
// lower exact Z). It stands in for pagmo::nlopt and pagmo::ipopt, which Debian's pagmo 2.18 is built without
// (docs/pagmo.md), so that a pagmo user can still chain MSPGPP -> a local optimiser:
//
//   pop = pagmo::algorithm(MspgppAlgorithm(200, 5, 1)).evolve(pop);
//   pop = pagmo::algorithm(RefineAlgorithm("nlopt:LD_SLSQP", 3)).evolve(pop);
#include <pagmo/population.hpp>
#include <pagmo/threading.hpp>

#include <memory>
#include <string>

#include "sprout/pipeline/refiner.hpp"

namespace sprout::pagmo_adapter {

class RefineAlgorithm {
 public:
  // nlopt:LD_SLSQP on the best individual, 2000 evaluations.
  RefineAlgorithm();
  // refiner: a name of `sprout list` ("nlopt" is nlopt:LD_SLSQP); throws InputError if unknown.
  explicit RefineAlgorithm(const std::string& refiner, std::size_t individuals = 1,
                           RefineBudget budget = {});

  // Throws std::invalid_argument when the population's problem is not a sprout PathProblem.
  pagmo::population evolve(pagmo::population pop) const;
  std::string get_name() const { return "sprout refiner " + name_; }
  std::string get_extra_info() const;
  // sprout's refiners are const and safe to call from several threads (Ipopt serialises itself).
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }

 private:
  std::string name_;
  std::size_t individuals_ = 1;
  RefineBudget budget_;
  std::shared_ptr<const Refiner> refiner_;
};

}  // namespace sprout::pagmo_adapter
