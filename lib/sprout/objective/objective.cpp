#include "sprout/objective/objective.hpp"

#include "sprout/path/obstacle_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sprout/base/input_error.hpp"
#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/objective/finite_difference.hpp"
#include "sprout/objective/standard_terms.hpp"

namespace sprout {
namespace {

void require_usable_weight(const std::string& name, double w) {
  if (!std::isfinite(w) || w < 0) {
    throw InputError("weights." + name, "must be a finite number >= 0");
  }
}

void require_path(const Waypoints& path) {
  if (path.size() < 2) throw std::invalid_argument("a path needs at least 2 waypoints");
}

}  // namespace

double Evaluation::term(const std::string& name) const {
  for (const auto& t : terms) {
    if (t.name == name) return t.value;
  }
  throw std::out_of_range("no cost term named '" + name + "'");
}

Objective::Objective(std::shared_ptr<const Scenario> scenario, SurrogateOptions options)
    : scenario_(std::move(scenario)), options_(options) {
  if (!scenario_) throw std::invalid_argument("Objective needs a scenario");
  solids_ = std::make_shared<const ObstacleModel>(*scenario_, /*threat_sphere=*/true);
  const Weights& w = scenario_->weights;
  terms_.push_back({std::make_shared<LengthTerm>(), w.length});              // b1 Z1
  terms_.push_back({std::make_shared<AltitudeTerm>(options_), w.altitude});  // b2 Z2
  terms_.push_back({std::make_shared<ThreatTerm>(options_), w.threat});      // b3 Z3
  terms_.push_back({std::make_shared<ManeuverTerm>(options_), w.maneuver});  // b4 Z4
}

std::size_t Objective::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (terms_[i].term->name() == name) return i;
  }
  std::string known;
  for (const auto& t : terms_) known += (known.empty() ? "" : ", ") + t.term->name();
  throw InputError("weights." + name, "no cost term of that name (terms: " + known + ")");
}

void Objective::add_term(std::shared_ptr<const CostTerm> term, double weight) {
  if (!term) throw std::invalid_argument("add_term: null term");
  const std::string name = term->name();
  const auto& named = scenario_->term_weights;
  if (const auto w = named.find(name); w != named.end()) weight = w->second;
  require_usable_weight(name, weight);
  for (const auto& t : terms_) {
    if (t.term->name() == name) throw InputError("weights." + name, "a term of that name exists");
  }
  terms_.push_back({std::move(term), weight});
}

void Objective::set_weight(const std::string& name, double weight) {
  require_usable_weight(name, weight);
  terms_[index_of(name)].weight = weight;
}

double Objective::weight(const std::string& name) const {
  return terms_[index_of(name)].weight;
}

namespace {

// A term's exact value; a term that throws, returns NaN or -inf, or is given a path of a length
// it is not defined for leaves `fault` set (the first one).
double guarded_value(const CostTerm& term, const Scenario& scenario, const Waypoints& path,
                     std::string& fault) {
  double v = std::numeric_limits<double>::quiet_NaN();
  const std::size_t defined = term.defined_waypoints();
  if (defined != 0 && path.size() != defined) {
    if (fault.empty()) {
      fault = "cost term '" + term.name() + "' is defined for paths of " + std::to_string(defined) +
              " waypoints, not " + std::to_string(path.size());
    }
    return v;
  }
  try {
    v = term.value(scenario, path);
  } catch (const std::exception& e) {
    if (fault.empty()) fault = "cost term '" + term.name() + "' threw: " + e.what();
    return v;
  } catch (...) {
    if (fault.empty()) fault = "cost term '" + term.name() + "' threw an unknown exception";
    return v;
  }
  if (fault.empty() && (std::isnan(v) || v == -std::numeric_limits<double>::infinity())) {
    fault = "cost term '" + term.name() + "' returned " + (std::isnan(v) ? "NaN" : "-inf");
  }
  if (v == -std::numeric_limits<double>::infinity()) v = std::numeric_limits<double>::quiet_NaN();
  return v;
}

// Why an infinite term refuses the path, in its own words when it has them.
std::string infinite_reason(const CostTerm& term, const Scenario& scenario, const Waypoints& path) {
  std::string reason;
  try {
    reason = term.infeasibility(scenario, path);
  } catch (...) {
    reason.clear();
  }
  return reason.empty() ? "the term is infinite" : reason;
}

}  // namespace

std::vector<double> Objective::term_values(const Waypoints& path, std::string* fault) const {
  std::string local;
  std::string& first_fault = fault ? *fault : local;
  std::vector<double> values;
  values.reserve(terms_.size());
  for (const auto& t : terms_)
    values.push_back(guarded_value(*t.term, *scenario_, path, first_fault));
  return values;
}

Evaluation Objective::evaluate(const Waypoints& path) const {
  require_path(path);
  Evaluation e;
  e.safety = assess_safety(*scenario_, path);
  const std::vector<double> values = term_values(path, &e.fault);
  double z = 0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    e.terms.push_back({terms_[i].term->name(), terms_[i].weight, values[i]});
    if (std::isinf(values[i])) {
      // +inf is a term's way to refuse a path, at any weight (0 * inf would be NaN).
      e.infinite_terms.push_back(
          {terms_[i].term->name(), infinite_reason(*terms_[i].term, *scenario_, path)});
      continue;
    }
    z += terms_[i].weight * values[i];  // eq. 12
  }
  // A zero weight never hides infeasibility (cost-model §5); a faulty term makes the path
  // unusable rather than silently cheap.
  e.feasible = e.safety.feasible && e.fault.empty() && e.infinite_terms.empty() && !std::isnan(z);
  e.total = e.feasible ? z : std::numeric_limits<double>::infinity();
  return e;
}

double Objective::total(const Waypoints& path) const {
  require_path(path);
  if (!solids_->path_clear(path)) return std::numeric_limits<double>::infinity();
  std::string fault;
  const std::vector<double> values = term_values(path, &fault);
  double z = 0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    if (std::isinf(values[i])) return std::numeric_limits<double>::infinity();  // as evaluate()
    z += terms_[i].weight * values[i];
  }
  return (std::isnan(z) || !fault.empty()) ? std::numeric_limits<double>::infinity() : z;
}

double Objective::surrogate(const Waypoints& path, Waypoints* grad) const {
  require_path(path);
  if (grad) grad->assign(path.size(), Vec3::Zero());
  Waypoints term_grad;
  double z = 0;
  for (const auto& t : terms_) {
    if (t.weight == 0) continue;
    Waypoints* g = nullptr;
    if (grad) {
      term_grad.assign(path.size(), Vec3::Zero());
      g = &term_grad;
    }
    z += t.weight * term_surrogate(*t.term, *scenario_, path, g, options_);
    if (grad) {
      for (std::size_t i = 0; i < path.size(); ++i) (*grad)[i] += t.weight * term_grad[i];
    }
  }
  if (options_.penalty_weight > 0) {
    if (grad) term_grad.assign(path.size(), Vec3::Zero());
    z += options_.penalty_weight *
         feasibility_penalty(*scenario_, path, grad ? &term_grad : nullptr);
    if (grad) {
      for (std::size_t i = 0; i < path.size(); ++i) {
        (*grad)[i] += options_.penalty_weight * term_grad[i];
      }
    }
  }
  return z;
}

std::string first_infeasibility(const Evaluation& e) {
  if (e.feasible) return {};
  if (!e.safety.violations.empty()) return e.safety.violations.front().message;
  if (!e.infinite_terms.empty()) {
    return "cost term '" + e.infinite_terms.front().term + "': " + e.infinite_terms.front().reason;
  }
  if (!e.fault.empty()) return e.fault;
  return "its cost is not a number";
}

void require_known_weights(const Objective& objective) {
  for (const auto& [name, weight] : objective.scenario().term_weights) {
    bool known = false;
    std::string names;
    for (const auto& t : objective.terms()) {
      known = known || t.term->name() == name;
      names += (names.empty() ? "" : ", ") + t.term->name();
    }
    if (!known) {
      throw InputError("weights." + name,
                       "no cost term of that name (terms: " + names +
                           "); a plugin's term needs its plugin loaded (--plugin FILE, or the "
                           "scenario's \"plugins\")");
    }
  }
}

void require_defined_waypoints(const Objective& objective) {
  const std::size_t samples = objective.scenario().evaluation.samples;
  for (const auto& t : objective.terms()) {
    const std::size_t defined = t.term->defined_waypoints();
    if (defined != 0 && defined != samples) {
      throw InputError("evaluation.samples",
                       "is " + std::to_string(samples) + ", but the cost term '" + t.term->name() +
                           "' is defined for paths of " + std::to_string(defined) +
                           " waypoints; set it to " + std::to_string(defined));
    }
  }
}

std::vector<std::string> terms_without_gradient(const Objective& objective) {
  std::vector<std::string> names;
  for (const auto& t : objective.terms()) {
    if (!t.term->has_gradient()) names.push_back(t.term->name());
  }
  return names;
}

}  // namespace sprout
