#pragma once
// The refiner interface: a local optimiser that polishes the seeders' candidates (their B-spline
// control points) against the same objective. A refiner only proposes; refine() scores every
// proposed point by EXACT Z and keeps the seed unless one is feasible and cheaper
// (refine_acceptance.hpp), so that no backend, built-in or a user's own, can make a path worse.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sprout/pipeline/named_options.hpp"
#include "sprout/pipeline/named_registry.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout {

// Per candidate; 0 means "no limit".
struct RefineBudget {
  std::size_t evaluations = 2000;  // objective (and constraint) evaluations
  std::size_t iterations = 0;
  double seconds = 0;
  // Refine only the competitive candidates: those whose exact Z is at most (1 + within) times
  // the best candidate's (for a negative best, within |best| above it); the others keep their
  // seeds, reported "skipped". A corridor that starts far costlier rarely ends cheaper, and its
  // solve is often the longest (docs/comparison.md, SPSO's benchmark). 0: refine every candidate
  // (the default; the front ends use kDefaultRefineWithin, 0 too).
  double within = 0;
  // Optional: a stop request ends the solve at its next check, as a spent time budget does, and
  // candidates not yet started keep their seeds; each finished candidate is reported to it
  // (stage "refine").
  RunControl* control = nullptr;
};

// The `within` of the command line's, Python's, bench's and batch's plans (PlanSetup, BenchConfig):
// every candidate. 0.1 cuts SPSO's refine stage to a third for the same results, but on `paper`
// RRT's worst run of `bench --iterations 50` ends at 1162.0 instead of 1070.7, its winning
// corridor's seed being more than 10 % above the best seed (docs/refinement.md).
inline constexpr double kDefaultRefineWithin = 0;

// One point a solver offers for a candidate.
struct ProposedPoint {
  // A clamped B-spline of the problem's degree (at least degree + 1 control points; the built-in
  // refiners keep the seed's number), start and target pinned (FlatObjective::control_points
  // turns a solver's vector into them).
  Waypoints control_points;
  // How the report calls it when it is taken over the solver's own answer (the first point),
  // e.g. "the best feasible iterate"; empty: the report does not say which point was taken.
  std::string name;
};

// What a refiner returns for one candidate: what its solver offers, not yet judged.
struct RefineProposal {
  // First the solver's own answer (its final point), then any other point it visited that may
  // be better (e.g. the best feasible iterate: SLSQP may end on a point worse than one it passed,
  // an interior method stopped early on an infeasible one). Empty when the run produced nothing
  // to trust (a faulty objective, a failed solve): `message` then says why.
  std::vector<ProposedPoint> points;
  std::string status;  // the solver's status word, e.g. "success", "maxeval", "failure"
  // How the solver stopped, when the status word does not say it all (e.g. "Ipopt stopped: the
  // evaluation budget (2000) is spent"); the report's message leads with it.
  std::string message;
  std::size_t iterations = 0, evaluations = 0;
};

// What happened to one candidate.
struct RefineReport {
  double before = 0;      // exact Z of the seed
  double after = 0;       // exact Z of the kept path (the seed's if no proposal was accepted)
  bool accepted = false;  // a proposed point replaced the seed
  std::string route_before, route_after;  // the seed's route and the kept path's (route.hpp)
  std::string status;                     // the solver's status word (RefineProposal::status)
  std::string message;                    // why, in a sentence (always set when not accepted)
  std::size_t iterations = 0, evaluations = 0;
  double seconds = 0;
};

struct RefineResult {
  std::vector<Candidate> candidates;  // each seed or its accepted refinement, best exact Z first
  std::vector<RefineReport> reports;  // one per input candidate, in the input order
  double seconds = 0;
};

class Refiner {
 public:
  virtual ~Refiner() = default;

  // What the solver offers for one candidate, from the seed's own control points, within
  // `budget`. It scores nothing and decides nothing: refine() re-scores each point by exact Z and
  // accepts the best feasible one only if it is cheaper than the seed. Should not throw for a
  // solver failure or a faulty objective (return no points and say why in `message`); whatever
  // it throws but an InputError, refine() reports as that candidate's failure with the seed kept.
  virtual RefineProposal propose(const Problem& problem, const Candidate& seed,
                                 const RefineBudget& budget) const = 0;
  // False when two propose() calls must not overlap (e.g. a solver with global state):
  // refine() then runs the candidates one after another whatever `threads` asks.
  virtual bool thread_safe() const { return true; }
  // Exact evaluations per candidate of the control-point shortcut (control_shortcut.hpp) that the
  // pipeline runs before this refiner when the request does not say: a solver that does better
  // from the seeder's own path (an interior-point method, which the straightened spans bring to
  // the constraints' edge) returns 0.
  virtual std::size_t default_shortcut_evaluations() const { return 200; }

  // Every candidate, on up to `threads` threads at once (0: one per core), ranked by exact Z.
  // The result is the same for every thread count (timings aside): each candidate is refined
  // alone, from its own seed, and the reports keep the input order. Never throws for a
  // solver failure or a faulty objective: the seed is kept and its report says why. Rethrows,
  // after every thread has ended, an InputError (an impossible request, e.g. bad options) or
  // anything not derived from std::exception, the first in candidate order.
  RefineResult refine(const Problem& problem, const std::vector<Candidate>& candidates,
                      const RefineBudget& budget, std::size_t threads = 1) const;
};

// How many threads refine() uses for `candidates` candidates when asked for `threads`
// (0: available_cores(), at least 1): never more than the candidates, and 1
// when the refiner is not thread_safe(). At least 1.
std::size_t refine_threads(const Refiner& refiner, std::size_t threads, std::size_t candidates);
// The most threads the front ends accept (--threads, Python's threads): far above any core
// count sprout runs on, low enough that a typo cannot start thousands of threads.
constexpr std::size_t kMaxRefineThreads = 256;

struct RefinerInfo {
  std::string name;
  std::string description;
  std::vector<std::string> capabilities;  // "gradient", "constraints", "derivative_free"
  std::vector<OptionSpec> options;
  std::function<std::unique_ptr<Refiner>(const OptionValues&)> create;
};

struct RefinerRegistryTraits {
  static constexpr const char* option = "refiner";
  static constexpr const char* kind = "refiner";
  static constexpr const char* also_valid = "none, ";
};
// Refiners by name, filled by register_builtin_refiners() (sprout/refine/builtin_refiners.hpp).
using RefinerRegistry = NamedRegistry<RefinerInfo, RefinerRegistryTraits>;

}  // namespace sprout
