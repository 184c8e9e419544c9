#pragma once
// The objective Z = sum_i b_i Z_i (paper eq. 12) over pluggable cost terms, exact and smooth.
#include <memory>
#include <string>
#include <vector>

#include "sprout/objective/cost_term.hpp"
#include "sprout/objective/feasibility.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

class ObstacleModel;  // sprout/path/obstacle_model.hpp

// A term whose exact value is +inf for a path: the path is infeasible, whatever the weight.
struct InfiniteTerm {
  std::string term;
  std::string reason;  // CostTerm::infeasibility, or "the term is infinite"
};

struct TermValue {
  std::string name;
  double weight;
  double value;  // unweighted Z_i
};

// The exact evaluation of one path (cost-model §6).
struct Evaluation {
  bool feasible = false;
  double total = 0;                          // Z; +inf when infeasible
  std::vector<TermValue> terms;              // every term, in the objective's order
  SafetyReport safety;                       // violations, clearances, angles
  std::vector<InfiniteTerm> infinite_terms;  // terms that make the path infeasible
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

  // A term of the user's own, with this weight unless the scenario's weights name it (then the
  // scenario's). Throws InputError on a duplicate name or a negative/non-finite weight.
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
  // is not null it is resized to the path and overwritten with the gradient; a term without an
  // analytic gradient is differentiated by central differences (finite_difference.hpp).
  double surrogate(const Waypoints& path, Waypoints* grad) const;

 private:
  std::size_t index_of(const std::string& name) const;
  std::shared_ptr<const Scenario> scenario_;
  // The scenario's solids at R_hard: total()'s feasibility verdict (ObstacleModel::path_clear).
  std::shared_ptr<const ObstacleModel> solids_;
  SurrogateOptions options_;
  std::vector<WeightedTerm> terms_;
};

// Why an evaluation is not feasible, in one line: its first violation, infinite term or fault;
// empty when it is feasible.
std::string first_infeasibility(const Evaluation& evaluation);

// Throws InputError("weights.NAME") for a weight of the scenario's that names no term of the
// objective: call it once every term is in (PluginSet::add_terms_to does).
void require_known_weights(const Objective& objective);

// Throws InputError("evaluation.samples") when a term is defined for a number of waypoints
// (CostTerm::defined_waypoints) other than the scenario's evaluation.samples: plan_path plans
// paths of that many waypoints, so it checks this first.
void require_defined_waypoints(const Objective& objective);

// The names of the objective's terms that are differentiated by central differences.
std::vector<std::string> terms_without_gradient(const Objective& objective);

}  // namespace sprout
