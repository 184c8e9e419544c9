#pragma once
// The objective Z = sum_i b_i Z_i (paper eq. 12) over pluggable cost terms, exact and smooth.
#include <memory>
#include <string>
#include <vector>

#include "sprout/objective/cost_term.hpp"
#include "sprout/objective/feasibility.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

struct TermValue {
  std::string name;
  double weight;
  double value;  // unweighted Z_i
};

// The exact evaluation of one path (cost-model §6).
struct Evaluation {
  bool feasible = false;
  double total = 0;              // Z; +inf when infeasible
  std::vector<TermValue> terms;  // every term, in the objective's order
  SafetyReport safety;           // violations, clearances, angles
  // Set when a cost term threw or returned NaN: the path is then unusable (not feasible, Z
  // infinite) rather than a crash or a silently cheap path.
  std::string fault;
  double term(const std::string& name) const;  // unweighted value; throws when unknown
};

class Objective {
 public:
  struct WeightedTerm {
    std::shared_ptr<const CostTerm> term;
    double weight;
  };

  // The paper's objective: Z1..Z4 (length, altitude, threat, maneuver) with the scenario's weights.
  explicit Objective(std::shared_ptr<const Scenario> scenario, SurrogateOptions options = {});

  const Scenario& scenario() const { return *scenario_; }
  std::shared_ptr<const Scenario> scenario_ptr() const { return scenario_; }
  const SurrogateOptions& surrogate_options() const { return options_; }
  const std::vector<WeightedTerm>& terms() const { return terms_; }

  // A term of the user's own. Throws InputError on a duplicate name or a negative/non-finite
  // weight.
  void add_term(std::shared_ptr<const CostTerm> term, double weight);
  // Throws InputError naming the term when there is none of that name, or the weight is bad.
  void set_weight(const std::string& name, double weight);
  double weight(const std::string& name) const;

  // The exact Z with every term and the safety report. A path needs at least 2 waypoints.
  Evaluation evaluate(const Waypoints& path) const;
  // The unweighted exact value of every term, in order. A term that throws or returns NaN gives
  // NaN, and `fault` (when not null and still empty) says which: such a path is unusable.
  std::vector<double> term_values(const Waypoints& path, std::string* fault = nullptr) const;
  // Only Z: +inf when infeasible. Cheaper than evaluate() (no report text).
  double total(const Waypoints& path) const;
  // The smooth surrogate: sum_i b_i surrogate_i + penalty_weight * feasibility_penalty. When grad
  // is not null it is resized to the path and overwritten with the gradient.
  double surrogate(const Waypoints& path, Waypoints* grad) const;

 private:
  std::size_t index_of(const std::string& name) const;
  std::shared_ptr<const Scenario> scenario_;
  SurrogateOptions options_;
  std::vector<WeightedTerm> terms_;
};

}  // namespace sprout
