#pragma once
// The bridge between a pagmo algorithm's run and sprout's SeedRecorder: every decision vector the
// algorithm evaluates is scored exactly and offered to the recorder's pool (so that a pagmo seeder
// returns k distinct candidates and a history like any other), and the recorder's budget can stop
// the run between two iterations.
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include <cstddef>
#include <string>
#include <utility>

#include "sprout/pagmo/path_problem.hpp"
#include "sprout/pipeline/seed_recorder.hpp"

namespace sprout::pagmo_adapter {

// Thrown from fitness() when an iteration boundary finds the budget spent; the seeder catches it.
struct StopRun {};

class RunTracker {
 public:
  RunTracker(SeedRecorder& recorder, const PathProblem& problem);

  // For a whole-run algorithm (algorithm_catalogue.hpp): from now on an iteration ends every
  // `per_iteration` evaluations, `boundaries` times at most (the last iteration ends with the
  // run). At each boundary the budget is checked; StopRun ends the run when it is spent.
  void schedule(std::size_t per_iteration, std::size_t boundaries);
  // Ends the running iteration (recorded in the history) if it evaluated anything.
  void end_iteration();

  // The fitness of x in the problem's form; the path is scored exactly once by the recorder.
  pagmo::vector_double fitness(const pagmo::vector_double& x);
  const PathProblem& problem() const { return problem_; }

 private:
  SeedRecorder& recorder_;
  const PathProblem& problem_;
  std::size_t in_iteration_ = 0;
  std::size_t per_iteration_ = 0, boundaries_left_ = 0;
};

// The UDP the algorithm sees: the PathProblem's bounds and shape, fitness through the tracker.
// Thread safety none: it writes the recorder. It points at the tracker, which outlives the run.
class RecordedProblem {
 public:
  RecordedProblem() = default;
  explicit RecordedProblem(RunTracker* tracker) : tracker_(tracker) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
  pagmo::vector_double::size_type get_nobj() const;
  pagmo::vector_double::size_type get_nic() const;
  std::string get_name() const;
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }

 private:
  const PathProblem& problem() const;
  RunTracker* tracker_ = nullptr;
};

}  // namespace sprout::pagmo_adapter
