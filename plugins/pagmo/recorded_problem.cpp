#include "sprout/pagmo/recorded_problem.hpp"

#include <cmath>
#include <stdexcept>

namespace sprout::pagmo_adapter {

RunTracker::RunTracker(SeedRecorder& recorder, const PathProblem& problem)
    : recorder_(recorder), problem_(problem) {
  if (problem.form() != Form::penalty && problem.form() != Form::constrained) {
    throw std::invalid_argument("a pagmo seeder needs a single-objective form");
  }
}

void RunTracker::schedule(std::size_t per_iteration, std::size_t boundaries) {
  per_iteration_ = per_iteration;
  boundaries_left_ = boundaries;
}

void RunTracker::end_iteration() {
  if (in_iteration_ == 0) return;
  recorder_.end_iteration();
  in_iteration_ = 0;
}

pagmo::vector_double RunTracker::fitness(const pagmo::vector_double& x) {
  if (per_iteration_ > 0 && boundaries_left_ > 0 && in_iteration_ == per_iteration_) {
    end_iteration();
    --boundaries_left_;
    if (!recorder_.may_continue()) throw StopRun{};
  }
  ++in_iteration_;
  const double z = recorder_.offer_controls(problem_.control_points(x));
  const PathModel& model = problem_.model();
  if (problem_.form() == Form::penalty) {
    return {std::isfinite(z) ? z : problem_.infeasible_score(model.path(x.data()))};
  }
  // Constrained: Z when feasible is sum b_i Z_i already; otherwise the exact terms are weighed.
  const double weighted = std::isfinite(z) ? z : model.exact(model.path(x.data())).weighted;
  pagmo::vector_double f{std::isnan(weighted) ? kUnusableScore : weighted};
  f.resize(1 + model.constraint_count());
  model.constraints(x.data(), f.data() + 1, nullptr);
  return f;
}

const PathProblem& RecordedProblem::problem() const {
  if (!tracker_) throw std::logic_error("RecordedProblem: default-constructed, no run to record");
  return tracker_->problem();
}

pagmo::vector_double RecordedProblem::fitness(const pagmo::vector_double& x) const {
  if (!tracker_) throw std::logic_error("RecordedProblem: default-constructed, no run to record");
  return tracker_->fitness(x);
}

std::pair<pagmo::vector_double, pagmo::vector_double> RecordedProblem::get_bounds() const {
  return problem().get_bounds();
}

pagmo::vector_double::size_type RecordedProblem::get_nobj() const {
  return problem().get_nobj();
}
pagmo::vector_double::size_type RecordedProblem::get_nic() const {
  return problem().get_nic();
}

std::string RecordedProblem::get_name() const {
  return problem().get_name() + ", recorded";
}

}  // namespace sprout::pagmo_adapter
