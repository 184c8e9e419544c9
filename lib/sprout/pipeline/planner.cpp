#include "sprout/pipeline/planner.hpp"

#include <algorithm>
#include <chrono>

#include "sprout/base/input_error.hpp"
#include "sprout/base/parallel_for.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/pipeline/refine_acceptance.hpp"

namespace sprout {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The smaller of two limits where 0 means "none".
double tighter(double a, double b) {
  if (a <= 0) return b;
  if (b <= 0) return a;
  return std::min(a, b);
}

// The straight start-target line as a candidate: the problem's B-spline with its control points
// evenly along the line (whose samples lie on it), scored exactly.
Candidate straight_line_candidate(const Problem& problem) {
  const Scenario& s = problem.scenario();
  const std::size_t n = s.evaluation.samples;
  const std::size_t m = problem.spline.control_points;
  Candidate c;
  if (problem.spline.degree >= 1 && m >= static_cast<std::size_t>(problem.spline.degree) + 1) {
    c.control_points = straight_path(s, m);
    c.path = BSplineBasis(m, problem.spline.degree, n).evaluate(c.control_points);
  } else {
    c.path = straight_path(s, n);
  }
  c.evaluation = problem.objective->evaluate(c.path);
  c.route = route_of(s, c.path);
  return c;
}

// Runs an optional stage (the shortcut, the polish) into `stage`: bad input stops the plan, any
// other failure (e.g. a user's cost term that throws) marks the stage failed, says that `kept`
// stands instead, and the plan goes on; its time is recorded either way.
template <typename Run, typename Undo>
void run_optional_stage(StageOutcome& stage, const char* what, const char* kept, Run run,
                        Undo undo) {
  const auto started = std::chrono::steady_clock::now();
  try {
    run();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    undo();
    stage.status = "failed";
    stage.message = std::string("the ") + what + " failed; " + kept + " stands: " + e.what();
  }
  stage.seconds = seconds_since(started);
}

// The waypoint polish of the best refined path (waypoint_polish.hpp), within what is left of
// the time limit; a polished path that ranks lower than another candidate cannot happen (it only
// gets cheaper), but the candidates are re-ranked all the same.
void polish_best(const Problem& problem, const PlanRequest& request,
                 std::chrono::steady_clock::time_point started, PlanResult& out) {
  const std::size_t evaluations = request.polish_evaluations.value_or(kDefaultPolishEvaluations);
  if (evaluations == 0 || out.candidates.empty()) return;
  double seconds = 0;
  if (request.time_limit > 0) {
    seconds = request.time_limit - seconds_since(started);
    if (seconds <= 0) {
      out.polish_stage.status = "skipped";
      out.polish_stage.message = "no time left for the polish within --time-limit";
      return;
    }
  }
  run_optional_stage(
      out.polish_stage, "polish", "the refined path",
      [&] {
        out.polish = polish_waypoints(problem, out.candidates.front(), evaluations, seconds,
                                      request.threads, request.control);
        if (!out.polish->skipped.empty()) {
          out.polish_stage.status = "skipped";
          out.polish_stage.message = out.polish->skipped;
        } else if (out.polish->moves > 0) {
          out.candidates.front() = out.polish->candidate;
          rank_candidates(out.candidates);
        }
      },
      [&] { out.polish.reset(); });
}

}  // namespace

std::string PlanResult::failure_reason() const {
  if (found()) return {};
  if (seed_stage.status == "failed") return "no feasible path: " + seed_stage.message;
  const std::string in = " in " + std::to_string(seeding.iterations) + " iteration(s)";
  const Candidate* least = seeding.best_infeasible.empty() ? nullptr : &seeding.best_infeasible[0];
  if (!least || straight_line_reported) {
    const std::string advice =
        seeding.advice.empty()
            ? "try --iterations " + std::to_string(2 * seeding.iterations) + " or another --seeder"
            : seeding.advice;
    std::string blocks;  // what blocks the straight line, a hint to what blocks the way
    if (least) {
      for (const auto& v : least->evaluation.safety.violations) {
        blocks += (blocks.empty() ? "" : "; ") + v.message;
      }
    }
    const std::string line =
        !straight_line_reported ? ""
        : blocks.empty()
            ? "; the straight start-target line is reported instead"
            : "; the straight start-target line is reported instead; it fails: " + blocks;
    return "no feasible path: no path reached the target" + in + ": " + advice + line;
  }
  return "no feasible path" + in +
         "; the least infeasible one is reported: " + first_infeasibility(least->evaluation);
}

PlanResult plan_path(const Problem& problem, const Seeder& seeder, const Refiner* refiner,
                     const PlanRequest& request) {
  if (!(request.time_limit >= 0)) throw InputError("time_limit", "must be >= 0");
  if (!(request.seed_time_share > 0 && request.seed_time_share <= 1)) {
    throw InputError("seed_time_share", "must be in (0, 1]");
  }
  validate_threads(request.threads);
  require_defined_waypoints(*problem.objective);
  const auto started = std::chrono::steady_clock::now();
  PlanResult out;

  SeedRequest seeding = request.seeding;
  seeding.threads = request.threads;
  seeding.control = request.control;
  const double seed_share = refiner ? request.seed_time_share : 1.0;
  seeding.budget.seconds = tighter(seeding.budget.seconds, request.time_limit * seed_share);
  try {
    out.seeding = seeder.seed(problem, seeding);
  } catch (const InputError&) {
    throw;  // a bad option or request: the user's to fix
  } catch (const std::exception& e) {
    out.seed_stage.status = "failed";
    out.seed_stage.message = std::string("the seeder failed: ") + e.what();
  }
  out.seed_stage.seconds = seconds_since(started);
  out.candidates = out.seeding.candidates;
  if (!out.found() && out.seeding.best_infeasible.empty()) {
    // Nothing reached the target: the straight line stands in. Feasible (and the seeder did not
    // fail), it is the seed, said in the seed stage's message; otherwise it is reported as the
    // least infeasible path, so that the report, the figures and the message show what blocks
    // the way.
    Candidate line = straight_line_candidate(problem);
    out.straight_line_reported = true;
    if (line.evaluation.feasible && out.seed_stage.status == "ok") {
      out.seed_stage.message = "the seeder found no path in " +
                               std::to_string(out.seeding.iterations) +
                               " iteration(s); the straight start-target line is feasible and "
                               "stands as the seed";
      out.seeding.candidates.push_back(std::move(line));
      out.candidates = out.seeding.candidates;
    } else {
      out.seeding.best_infeasible.push_back(std::move(line));
    }
  }

  if (refiner && out.found() && stop_requested(request.control)) {
    out.refine_stage.status = "skipped";
    out.refine_stage.message = "the run was interrupted";
  } else if (refiner && out.found()) {
    RefineBudget budget = request.refine_budget;
    budget.control = request.control;
    double left = request.time_limit > 0 ? request.time_limit - seconds_since(started) : 0;
    if (request.time_limit > 0 && left <= 0) {
      out.refine_stage.status = "skipped";
      out.refine_stage.message = "no time left for refinement within --time-limit";
    } else {
      const std::size_t n = out.candidates.size();
      const std::size_t threads = refine_threads(*refiner, request.threads, n);
      const std::size_t shortcut_evaluations =
          request.shortcut_evaluations.value_or(refiner->default_shortcut_evaluations());
      if (shortcut_evaluations > 0) {
        // A tenth of the time left at most, shared as the refinement's is.
        const std::size_t shortcut_threads = worker_count(request.threads, n);
        const std::size_t rounds = (n + shortcut_threads - 1) / shortcut_threads;
        const double each = request.time_limit > 0 ? 0.1 * left / static_cast<double>(rounds) : 0;
        report_stage(request.control, "shortcut", 0, n, out.candidates.front().evaluation.total);
        run_optional_stage(
            out.shortcut_stage, "shortcut", "the seeds",
            [&] {
              out.shortcut = shortcut_candidates(problem, out.candidates, shortcut_evaluations,
                                                 each, request.threads, request.control);
              out.candidates = out.shortcut->candidates;
              rank_candidates(out.candidates);
            },
            [&] { out.shortcut.reset(); });
        if (request.time_limit > 0) left = std::max(left - out.shortcut_stage.seconds, 1e-3);
      }
      if (request.time_limit > 0) {
        // Each thread takes the next candidate as it finishes one, so the refine stage lasts at
        // most ceil(n / threads) candidates' budgets end to end (left / n with one thread).
        const std::size_t rounds = (n + threads - 1) / threads;
        budget.seconds = tighter(budget.seconds, left / static_cast<double>(rounds));
      }
      const auto refine_started = std::chrono::steady_clock::now();
      try {
        out.refinement = refiner->refine(problem, out.candidates, budget, threads);
        if (!out.refinement->candidates.empty()) out.candidates = out.refinement->candidates;
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {
        out.refine_stage.status = "failed";
        out.refine_stage.message = std::string("the refiner failed; the seeds stand: ") + e.what();
      }
      out.refine_stage.seconds = seconds_since(refine_started);
      if (out.refinement && out.refine_stage.status == "ok")
        polish_best(problem, request, started, out);
    }
  } else if (refiner) {
    out.refine_stage.status = "skipped";
    out.refine_stage.message = "no feasible seed to refine";
  }
  out.interrupted = stop_requested(request.control);
  out.seconds = seconds_since(started);
  return out;
}

}  // namespace sprout
