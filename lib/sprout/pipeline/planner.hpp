#pragma once
// One planning run as a user asks for it: seed candidates with a seeder, refine them with a
// refiner (optional), all inside one wall-time limit. The command line, the Python module and
// users' programs call this, so that every front end plans the same way.
#include <optional>
#include <string>

#include "sprout/pipeline/control_shortcut.hpp"
#include "sprout/pipeline/refiner.hpp"
#include "sprout/pipeline/seeder.hpp"
#include "sprout/pipeline/waypoint_polish.hpp"

namespace sprout {

struct PlanRequest {
  SeedRequest seeding;         // seed, the seeder's budget and k (its threads are `threads`)
  RefineBudget refine_budget;  // per candidate
  // When refining: exact evaluations per candidate of the control-point shortcut that runs
  // between seeding and refinement (control_shortcut.hpp); 0: none, refinement starts from the
  // seeds themselves; unset: the refiner's default_shortcut_evaluations().
  std::optional<std::size_t> shortcut_evaluations;
  // When refining: exact evaluations of the waypoint polish of the best refined path
  // (waypoint_polish.hpp); 0: none; unset: kDefaultPolishEvaluations. It runs only where the
  // waypoints are free (as many control points as waypoints) and says so otherwise.
  std::optional<std::size_t> polish_evaluations;
  // The whole plan, seconds (0: none). When refining, the seeder may use at most
  // seed_time_share of it; refinement gets whatever is left, shared among the candidates.
  double time_limit = 0;
  double seed_time_share = 0.5;
  // Threads of the seeding (SeedRequest::threads) and candidates refined at once (0: one per
  // core; at most 256). The result does not depend on it (Refiner::refine).
  std::size_t threads = 0;
  // Optional: the caller's stop request and progress (run_control.hpp). A stop ends the stage
  // that runs at its next check; the stages after it are skipped; the best path so far is the
  // result, with PlanResult::interrupted set.
  RunControl* control = nullptr;
};

// How one stage ended: "ok", "skipped" (for example no time left) or "failed" (it threw; the
// stage before it stands).
struct StageOutcome {
  std::string status = "ok";
  std::string message;
  double seconds = 0;
};

struct PlanResult {
  // As the seeder returned it (candidates before refining); when no path of its reached the
  // target, the straight start-target line, scored exactly, stands in (straight_line_reported):
  // as the one seed candidate when it is feasible (seed_stage.message says so), otherwise in
  // best_infeasible.
  SeedResult seeding;
  std::optional<ShortcutStage> shortcut;   // when the shortcut ran (the refiner's starting points)
  std::optional<RefineResult> refinement;  // when a refiner ran
  std::optional<PolishResult> polish;      // when the polish was tried (after refinement)
  StageOutcome seed_stage, shortcut_stage, refine_stage, polish_stage;
  std::vector<Candidate> candidates;  // the final ones, best exact Z first
  double seconds = 0;                 // the whole plan
  bool straight_line_reported = false;
  bool interrupted = false;  // a stop request ended the plan early (PlanRequest::control)
  bool found() const { return !candidates.empty(); }
  // "no feasible path..." and why, in one sentence (empty when found()): when nothing reached
  // the target, the seeder's advice on what to change (SeedResult::advice) and what blocks the
  // straight line.
  std::string failure_reason() const;
};

// Never throws for a fault inside the seeder or refiner (it is reported in the stage outcome and
// the best feasible path found so far is kept); throws InputError for impossible requests.
PlanResult plan_path(const Problem& problem, const Seeder& seeder, const Refiner* refiner,
                     const PlanRequest& request);

}  // namespace sprout
