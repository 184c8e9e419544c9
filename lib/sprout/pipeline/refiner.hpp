#pragma once
// The refiner interface: a local optimiser that polishes the seeders' candidates (their B-spline
// control points) against the same objective, and returns the best by EXACT Z. A refined path
// replaces its seed only when it is feasible and its exact Z is lower (refine_acceptance.hpp).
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
};

// What happened to one candidate.
struct RefineReport {
  double before = 0;      // exact Z of the seed
  double after = 0;       // exact Z of what the refiner returned for it (the seed's if rejected)
  bool accepted = false;  // the refined path replaced the seed
  std::string route_before, route_after;  // the seed's route and the kept path's (route.hpp)
  std::string status;   // the solver's status word, e.g. "success", "maxeval", "failure"
  std::string message;  // why, in a sentence (always set when not accepted)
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

  // One candidate from its own control points; fills `report` (but for `seconds`, which
  // refine() measures) and returns the seed or its accepted refinement (refine_acceptance.hpp).
  // Should not throw for a solver failure or a faulty objective; whatever it throws but an
  // InputError, refine() reports as that candidate's failure with the seed kept.
  virtual Candidate refine_one(const Problem& problem, const Candidate& seed,
                               const RefineBudget& budget, RefineReport& report) const = 0;
  // False when two refine_one() calls must not overlap (e.g. a solver with global state):
  // refine() then runs the candidates one after another whatever `threads` asks.
  virtual bool thread_safe() const { return true; }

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
// (0: std::thread::hardware_concurrency(), at least 1): never more than the candidates, and 1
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
  static constexpr const char* option = "--refine";
  static constexpr const char* kind = "refiner";
  static constexpr const char* also_valid = "none, ";
};
// Refiners by name, filled by register_builtin_refiners() (sprout/refine/builtin_refiners.hpp).
using RefinerRegistry = NamedRegistry<RefinerInfo, RefinerRegistryTraits>;

}  // namespace sprout
