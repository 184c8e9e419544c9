#include "sprout/pagmo/path_problem.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sprout/io/scenario_io.hpp"

namespace sprout::pagmo_adapter {
namespace {

bool is_multi(Form f) {
  return f == Form::multi_objective || f == Form::multi_objective_penalty;
}
bool has_constraints(Form f) {
  return f == Form::constrained || f == Form::multi_objective;
}

Problem paper_problem() {
  auto scenario = std::make_shared<const Scenario>(resolve_scenario("paper"));
  return Problem{std::make_shared<const Objective>(scenario), SplineSpec{}};
}

}  // namespace

const char* to_string(Form form) {
  switch (form) {
    case Form::penalty:
      return "penalty";
    case Form::constrained:
      return "constrained";
    case Form::multi_objective:
      return "multi_objective";
    case Form::multi_objective_penalty:
      return "multi_objective_penalty";
  }
  return "unknown";
}

PathProblem::PathProblem() : PathProblem(paper_problem()) {}

PathProblem::PathProblem(const Problem& problem, Form form, ProblemOptions options)
    : model_(std::make_shared<const PathModel>(problem, std::move(options))), form_(form) {}

PathProblem::PathProblem(std::shared_ptr<const PathModel> model, Form form)
    : model_(std::move(model)), form_(form) {}

PathProblem PathProblem::with_form(Form form) const {
  return PathProblem(model_, form);
}

void PathProblem::check_size(const pagmo::vector_double& x) const {
  if (x.size() != model_->dimension()) {
    throw std::invalid_argument("sprout path problem: a decision vector of " +
                                std::to_string(x.size()) + " values, expected " +
                                std::to_string(model_->dimension()));
  }
}

Waypoints PathProblem::control_points(const pagmo::vector_double& x) const {
  check_size(x);
  return model_->flat().control_points(x.data());
}

pagmo::vector_double PathProblem::to_x(const Waypoints& control_points) const {
  return model_->flat().to_vector(control_points);
}

double PathProblem::infeasible_score(const Waypoints& path) const {
  // A user's cost term may throw or return NaN: the path scores kUnusableScore and the search
  // goes on (pagmo would otherwise abort the whole evolution).
  double s = kUnusableScore;
  try {
    s = model_->objective().surrogate(path, nullptr);
  } catch (const std::exception&) {
    return kUnusableScore;
  }
  return std::isfinite(s) ? std::min(kUnusableScore, model_->total_bound() + 1.0 + s)
                          : kUnusableScore;
}

double PathProblem::penalty_score(const Waypoints& path) const {
  const double z = model_->objective().total(path);
  return std::isfinite(z) ? z : infeasible_score(path);
}

pagmo::vector_double PathProblem::penalty_objectives(const Waypoints& path) const {
  const ExactTerms e = model_->exact(path);
  if (e.feasible) return e.values;
  const SmoothTerms s = model_->smooth(path, false);
  pagmo::vector_double f(e.values.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    f[i] = model_->term_bounds()[i] + 1.0 + s.values[i] + s.penalty;
  }
  return f;
}

pagmo::vector_double PathProblem::fitness(const pagmo::vector_double& x) const {
  check_size(x);
  const Waypoints path = model_->path(x.data());
  switch (form_) {
    case Form::penalty:
      return {penalty_score(path)};
    case Form::multi_objective_penalty:
      return penalty_objectives(path);
    case Form::constrained:
    case Form::multi_objective: {
      const ExactTerms e = model_->exact(path);
      const std::size_t head = form_ == Form::constrained ? 1 : e.values.size();
      pagmo::vector_double f(head + model_->constraint_count(), 0.0);
      if (form_ == Form::constrained) {
        f[0] = e.weighted;
      } else {
        std::copy(e.values.begin(), e.values.end(), f.begin());
      }
      model_->constraints(x.data(), f.data() + head, nullptr);
      return f;
    }
  }
  throw std::logic_error("sprout path problem: unknown form");
}

std::pair<pagmo::vector_double, pagmo::vector_double> PathProblem::get_bounds() const {
  return {model_->lower(), model_->upper()};
}

pagmo::vector_double::size_type PathProblem::get_nobj() const {
  return is_multi(form_) ? model_->term_count() : 1;
}

pagmo::vector_double::size_type PathProblem::get_nic() const {
  return has_constraints(form_) ? model_->constraint_count() : 0;
}

pagmo::sparsity_pattern PathProblem::gradient_sparsity() const {
  const std::size_t n = model_->dimension();
  const std::size_t objectives = get_nobj();
  pagmo::sparsity_pattern pattern;
  for (std::size_t r = 0; r < objectives; ++r) {
    for (std::size_t c = 0; c < n; ++c) pattern.emplace_back(r, c);
  }
  if (has_constraints(form_)) {
    const auto& columns = model_->constraint_columns();
    for (std::size_t r = 0; r < columns.size(); ++r) {
      for (std::size_t c : columns[r]) pattern.emplace_back(objectives + r, c);
    }
  }
  return pattern;
}

// In the order of gradient_sparsity(): the objective rows densely, then each constraint row's
// columns.
pagmo::vector_double PathProblem::gradient(const pagmo::vector_double& x) const {
  check_size(x);
  const std::size_t n = model_->dimension();
  pagmo::vector_double out;
  if (form_ == Form::penalty) {
    out.resize(n);
    model_->flat()(x.data(), out.data());  // the surrogate's gradient: F + 1 + s has the same
    return out;
  }
  const Waypoints path = model_->path(x.data());
  const SmoothTerms s = model_->smooth(path, true);
  const auto& terms = model_->objective().terms();
  if (form_ == Form::constrained) {
    std::vector<double> g(n, 0.0);
    for (std::size_t i = 0; i < terms.size(); ++i) {
      for (std::size_t c = 0; c < n; ++c) g[c] += terms[i].weight * s.gradients[i][c];
    }
    out = g;
  } else {
    const bool penalised = form_ == Form::multi_objective_penalty;
    for (std::size_t i = 0; i < terms.size(); ++i) {
      for (std::size_t c = 0; c < n; ++c) {
        out.push_back(s.gradients[i][c] + (penalised ? s.penalty_gradient[c] : 0.0));
      }
    }
  }
  if (has_constraints(form_)) {
    const std::size_t rows = model_->constraint_count();
    std::vector<double> values(rows), jacobian(rows * n);
    model_->constraints(x.data(), values.data(), jacobian.data());
    const auto& columns = model_->constraint_columns();
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c : columns[r]) out.push_back(jacobian[r * n + c]);
    }
  }
  return out;
}

std::string PathProblem::get_name() const {
  return std::string("sprout path problem (") + to_string(form_) + ")";
}

std::string PathProblem::get_extra_info() const {
  const Scenario& s = model_->problem().scenario();
  std::ostringstream out;
  out << "\tScenario: " << s.name
      << "\n\tControl points: " << model_->problem().spline.control_points << " (degree "
      << model_->problem().spline.degree << "), " << s.evaluation.samples
      << " waypoints\n\tInequality constraints available: " << model_->constraint_count()
      << "\n\tBound on feasible Z (infeasible offset): " << model_->total_bound() << "\n";
  return out.str();
}

}  // namespace sprout::pagmo_adapter
