#pragma once
// The refiner interface: a local optimiser that polishes the seeders' candidates (their B-spline
// control points) against the same objective, and returns the best by EXACT Z. A refined path
// replaces its seed only when it is feasible and its exact Z is lower (refine_acceptance.hpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sprout/named_options.hpp"
#include "sprout/named_registry.hpp"
#include "sprout/seeder.hpp"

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
  std::string status;     // the solver's status word, e.g. "success", "maxeval", "failure"
  std::string message;    // why, in a sentence (always set when not accepted)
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
  // Never throws for a solver failure or a faulty objective: the seed is kept and the report
  // says why. Throws InputError only for impossible requests (bad options).
  virtual RefineResult refine(const Problem& problem, const std::vector<Candidate>& candidates,
                              const RefineBudget& budget) const = 0;
};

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
// Refiners by name, filled by register_builtin_refiners() (refine/builtin_refiners.hpp).
using RefinerRegistry = NamedRegistry<RefinerInfo, RefinerRegistryTraits>;

}  // namespace sprout
