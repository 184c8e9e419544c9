// `sprout plan [SCENARIO] --seeder NAME ...`: seed candidate paths and report the best one.
#include <cstdio>
#include <iostream>

#include "builtin_seeders.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "scenario_argument.hpp"
#include "sprout/input_error.hpp"
#include "sprout/result_json.hpp"
#include "sprout/scenario_io.hpp"

namespace sprout::cli {
namespace {

struct PlanOptions {
  std::string scenario = "paper";
  std::string seeder = "mspgpp";
  std::uint64_t seed = 1;
  std::size_t iterations = 200;
  std::size_t evaluations = 0;
  double time_limit = 0;
  std::size_t candidates = 5;
  std::size_t control_points = 12;
  int degree = 3;
  std::vector<std::string> settings;
  std::string out;
};

void check_ranges(const PlanOptions& o) {
  if (o.iterations < 1 || o.iterations > 10000000) {
    throw InputError("--iterations", "must be between 1 and 10000000");
  }
  if (o.candidates < 1 || o.candidates > 100) {
    throw InputError("--candidates", "must be between 1 and 100");
  }
  if (o.degree < 1 || o.degree > 7) throw InputError("--degree", "must be between 1 and 7");
  if (o.control_points < std::max<std::size_t>(3, static_cast<std::size_t>(o.degree) + 1) ||
      o.control_points > 1000) {
    throw InputError("--control-points", "must be between max(3, degree + 1) and 1000");
  }
  if (!(o.time_limit >= 0) || o.time_limit > 1e6) {
    throw InputError("--time-limit", "must be between 0 (none) and 1e6 seconds");
  }
}

void print_summary(const PlanOptions& o, const Scenario& s, const SeedResult& r) {
  char line[512];
  if (r.found()) {
    const Evaluation& e = r.candidates.front().evaluation;
    std::snprintf(line, sizeof line,
                  "%s on '%s' (seed %llu): feasible, Z = %.2f (length %.1f m, altitude %.2f, "
                  "threat %.2f, maneuver %.3f); best at iteration %zu of %zu, %zu candidate(s), "
                  "%.3f s\n",
                  o.seeder.c_str(), s.name.c_str(), static_cast<unsigned long long>(o.seed),
                  e.total, e.term("length"), e.term("altitude"), e.term("threat"),
                  e.term("maneuver"), r.candidates.front().iteration, r.iterations,
                  r.candidates.size(), r.seconds);
  } else {
    std::snprintf(line, sizeof line,
                  "%s on '%s' (seed %llu): no feasible path in %zu iteration(s), %.3f s\n",
                  o.seeder.c_str(), s.name.c_str(), static_cast<unsigned long long>(o.seed),
                  r.iterations, r.seconds);
  }
  std::cerr << line;
}

int run_plan(const PlanOptions& o) {
  check_ranges(o);
  const SeederRegistry registry = builtin_seeder_registry();
  OptionValues options = registry.default_options(o.seeder);
  for (const auto& assignment : o.settings) options.assign(assignment);
  auto scenario = std::make_shared<const Scenario>(resolve_scenario(o.scenario));
  Problem problem{std::make_shared<const Objective>(scenario), {o.control_points, o.degree}};
  SeedRequest request{o.seed, {o.iterations, o.evaluations, o.time_limit}, o.candidates};
  const SeedResult result = registry.create(o.seeder, options)->seed(problem, request);

  nlohmann::json report = seed_result_to_json(result);
  report["scenario"] = scenario->name;
  report["seeder"] = o.seeder;
  report["seed"] = o.seed;
  report["options"] = options.to_json();
  emit_json(report, o.out);
  print_summary(o, *scenario, result);
  return result.found() ? 0 : 1;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  auto* command = app.add_subcommand("plan", "Plan a path: seed candidates, report the best");
  add_scenario_argument(*command, o->scenario);
  command->add_option("--seeder", o->seeder, "Seeder: mspgpp or pgpp (sprout list shows all)")
      ->capture_default_str();
  command->add_option("--seed", o->seed, "Random seed; the same seed gives the same result")
      ->capture_default_str();
  command->add_option("--iterations", o->iterations, "Iterations (MaxIt; paper: 200)")
      ->capture_default_str();
  command->add_option("--evaluations", o->evaluations, "Budget of exact evaluations (0: none)")
      ->capture_default_str();
  command->add_option("--time-limit", o->time_limit, "Wall-time budget in seconds (0: none)")
      ->capture_default_str();
  command->add_option("--candidates", o->candidates, "Distinct candidates kept (k)")
      ->capture_default_str();
  command->add_option("--control-points", o->control_points, "B-spline control points per path")
      ->capture_default_str();
  command->add_option("--degree", o->degree, "B-spline degree")->capture_default_str();
  command->add_option("--set", o->settings, "Seeder option name=value (repeatable)");
  command->add_option("--out", o->out, "Write the result JSON to this file (default stdout)");
  return {command, [o] { return run_plan(*o); }};
}

}  // namespace sprout::cli
