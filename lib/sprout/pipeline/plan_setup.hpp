#pragma once
// One planning run as a user gives it, by names and plain values: which seeder and refiner, their
// option assignments, the budgets, threads and time limit. validate() checks the ranges (as
// Ceres' Options::IsValid does) and build() resolves the names through the registries into the
// components and the PlanRequest of plan_path. The command line, the Python module and the
// benchmark set a run up through this, so that each checks and assembles it the same way.
//
// Errors are InputErrors naming the field in the library's own words: the members' names below
// ("iterations", "time_limit"), and "seeder_options.NAME" or "refiner_options.NAME" for an option
// setting. Each front end spells them its own way (the command line: "--iterations", "--set NAME").
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sprout/base/input_error.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout {

// The ranges a plan set-up accepts.
inline constexpr std::size_t kMaxIterations = 10000000;
inline constexpr std::size_t kMaxCandidates = 100;
inline constexpr int kMaxDegree = 7;
inline constexpr std::size_t kMaxControlPoints = 1000;
inline constexpr double kMaxTimeLimit = 1e6;  // seconds

// "nlopt" alone is nlopt:LD_SLSQP; every other name is itself. "none" refines nothing.
std::string resolve_refiner_alias(const std::string& name);
// The refiner names a user may give besides the registered ones: "none", "nlopt".
std::vector<std::string> refiner_aliases();

// One option of the seeder or of the refiner, name and value as the user gave them. `written`
// is the assignment as typed, when it was typed ("refine.steps=9"), for messages.
struct OptionSetting {
  enum class Target { seeder, refiner };
  Target target = Target::seeder;
  std::string name, value;  // name empty: `written` has no '='
  std::string written;
};

// An InputError about one option setting; `setting()` is it as written, so that a front end can
// quote it in its own words.
class SettingError : public InputError {
 public:
  SettingError(std::string field, std::string problem, std::string setting)
      : InputError(std::move(field), std::move(problem)), setting_(std::move(setting)) {}
  const std::string& setting() const { return setting_; }

 private:
  std::string setting_;
};

struct PlanSetup {
  std::string seeder = "mspgpp";
  std::string refiner = "nlopt";  // a registered name, an alias, or "none"
  std::uint64_t seed = 1;
  std::size_t iterations = 200;
  std::size_t evaluations = 0;  // 0: no limit
  std::size_t candidates = 5;
  std::size_t control_points = 12;
  int degree = 3;
  double time_limit = 0;  // the whole plan, seconds (0: none)
  std::size_t refine_evaluations = 2000;
  // Per refined candidate, before its solver; 0: none; unset: the refiner's default (200; ipopt 0).
  std::optional<std::size_t> shortcut_evaluations;
  // Of the best refined path, after its solver; 0: none; unset: kDefaultPolishEvaluations (it
  // runs only with as many control points as waypoints: waypoint_polish.hpp).
  std::optional<std::size_t> polish_evaluations;
  double refine_time_limit = 0;  // per refined candidate, seconds (0: none)
  // Refine only candidates whose Z is within this fraction of the best one's (RefineBudget::within;
  // 0, the default: all).
  double refine_within = kDefaultRefineWithin;
  std::size_t threads = 0;             // 0: one per core
  std::vector<OptionSetting> options;  // applied in this order

  // A seeder option, and a refiner option.
  void set_seeder_option(std::string name, std::string value);
  void set_refiner_option(std::string name, std::string value);

  // "name=value" to the seeder, "refine.name=value" to the refiner (the command line's --set).
  // One without '=' is kept, and refused by build_plan in its turn.
  void add_setting(const std::string& assignment);

  bool refining() const { return refiner != "none"; }
  // The registered refiner the run uses (the alias resolved); "none" when not refining.
  std::string refiner_method() const;

  // Throws the InputError of the first field out of range, in the order of the members.
  void validate() const;
};

// The control points and degree of the B-spline paths, alone (for runs that take no budget).
void validate_spline(std::size_t control_points, int degree);
void validate_threads(std::size_t threads);
void validate_iterations(std::size_t iterations);

// A set-up resolved: the components made, their options with defaults, and the request.
struct PlanAssembly {
  std::unique_ptr<Seeder> seeder;
  std::unique_ptr<Refiner> refiner;  // null when not refining
  OptionValues seeder_options, refiner_options;
  SplineSpec spline;
  PlanRequest request;
  std::string refiner_method;  // "none" when not refining
};

// Resolves the set-up's names (throwing the registries' InputErrors for unknown ones), applies
// its option settings in order (InputError "seeder_options.NAME" or "refiner_options.NAME", or
// a SettingError "refiner_options" for a refiner option when not refining), and makes the
// components. Call validate() first; build() does not check the ranges again.
PlanAssembly build_plan(const PlanSetup& setup, const SeederRegistry& seeders,
                        const RefinerRegistry& refiners);

}  // namespace sprout
