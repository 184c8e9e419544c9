#pragma once
// A cost term of the user's own that breaks the surrogate (throwing, or returning NaN) and leaves
// the exact Z alone: what every refiner must survive (the seed is kept, the report says why).
#include <limits>
#include <memory>
#include <stdexcept>

#include "sprout/objective/objective.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout::test {

class FaultyTerm final : public CostTerm {
 public:
  explicit FaultyTerm(bool throws) : throws_(throws) {}
  std::string name() const override { return "faulty"; }
  bool has_gradient() const override { return true; }
  double value(const Scenario&, const Waypoints&) const override { return 0; }
  double surrogate(const Scenario&, const Waypoints&, Waypoints*) const override {
    if (throws_) throw std::runtime_error("faulty term refuses on purpose");
    return std::numeric_limits<double>::quiet_NaN();
  }

 private:
  bool throws_;
};

// The problem's objective with a FaultyTerm added (weight 1).
inline Problem with_faulty_term(const Problem& problem, bool throws) {
  auto objective = std::make_shared<Objective>(*problem.objective);
  objective->add_term(std::make_shared<FaultyTerm>(throws), 1.0);
  return Problem{objective, problem.spline};
}

}  // namespace sprout::test
