// `sprout plan [SCENARIO] --seeder NAME ...`: seed candidate paths and report the best one.
#include <cstdio>
#include <iostream>
#include <limits>

#include "builtin_refiners.hpp"
#include "builtin_seeders.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "scenario_argument.hpp"
#include "seeder_setup.hpp"
#include "sprout/evaluation_json.hpp"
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
  std::string refine = "nlopt";
  double refine_time_limit = 0;
  std::size_t refine_evaluations = 2000;
};

// "nlopt" alone is NLopt's SLSQP, the default refiner.
std::string refiner_name(const std::string& name) {
  return name == "nlopt" ? "nlopt:LD_SLSQP" : name;
}

// --set name=value goes to the seeder, --set refine.name=value to the refiner.
void split_settings(const std::vector<std::string>& settings, OptionValues& seeder,
                    OptionValues* refiner) {
  for (const auto& s : settings) {
    if (s.rfind("refine.", 0) == 0) {
      if (!refiner) throw InputError("--set", "'" + s + "' needs a refiner (--refine is none)");
      refiner->assign(s.substr(7));
    } else {
      seeder.assign(s);
    }
  }
}

nlohmann::json stage_json(const char* stage, const std::string& method, double cost, double seconds,
                          std::size_t evaluations) {
  return {{"stage", stage},
          {"method", method},
          {"cost", finite_or_null(cost)},
          {"timing_ms", seconds * 1000.0},
          {"evaluations", evaluations}};
}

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

void print_summary(const PlanOptions& o, const Scenario& s, const SeedResult& r,
                   const std::string& refiner, double seed_cost) {
  char line[512];
  if (r.found()) {
    const Evaluation& e = r.candidates.front().evaluation;
    const std::string method = refiner.empty() ? o.seeder : o.seeder + " + " + refiner;
    char origin[160];
    if (refiner.empty()) {
      std::snprintf(origin, sizeof origin, "found at iteration %zu of %zu",
                    r.candidates.front().iteration, r.iterations);
    } else {
      std::snprintf(origin, sizeof origin,
                    "best seed Z %.2f; refined from the candidate of iteration %zu of %zu",
                    seed_cost, r.candidates.front().iteration, r.iterations);
    }
    std::snprintf(line, sizeof line,
                  "%s on '%s' (seed %llu): feasible, Z = %.2f (length %.1f m, altitude %.2f, "
                  "threat %.2f, maneuver %.3f); %s; %zu candidate(s); seeding %.3f s\n",
                  method.c_str(), s.name.c_str(), static_cast<unsigned long long>(o.seed), e.total,
                  e.term("length"), e.term("altitude"), e.term("threat"), e.term("maneuver"),
                  origin, r.candidates.size(), r.seconds);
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
  const SeederRegistry registry = cli_seeder_registry();
  const RefinerRegistry refiners = builtin_refiner_registry();
  OptionValues options = registry.default_options(o.seeder);
  const bool refining = o.refine != "none";
  const std::string refiner = refiner_name(o.refine);
  OptionValues refine_options = refining ? refiners.default_options(refiner) : OptionValues{};
  split_settings(o.settings, options, refining ? &refine_options : nullptr);
  if (!(o.refine_time_limit >= 0)) throw InputError("--refine-time-limit", "must be >= 0");
  auto scenario = std::make_shared<const Scenario>(resolve_scenario(o.scenario));
  Problem problem{std::make_shared<const Objective>(scenario), {o.control_points, o.degree}};
  SeedRequest request{o.seed, {o.iterations, o.evaluations, o.time_limit}, o.candidates};
  SeedResult result = registry.create(o.seeder, options)->seed(problem, request);

  nlohmann::json stages = nlohmann::json::array();
  const double seed_cost = result.found() ? result.candidates.front().evaluation.total
                                          : std::numeric_limits<double>::infinity();
  stages.push_back(stage_json("seed", o.seeder, seed_cost, result.seconds, result.evaluations));
  nlohmann::json seed_path =
      result.found() ? points_to_json(result.candidates.front().path) : nlohmann::json(nullptr);
  if (refining && result.found()) {
    const RefineBudget budget{o.refine_evaluations, 0, o.refine_time_limit};
    const RefineResult refined =
        refiners.create(refiner, refine_options)->refine(problem, result.candidates, budget);
    std::size_t evaluations = 0;
    nlohmann::json reports = nlohmann::json::array();
    for (const auto& r : refined.reports) {
      evaluations += r.evaluations;
      reports.push_back({{"before", finite_or_null(r.before)},
                         {"after", finite_or_null(r.after)},
                         {"accepted", r.accepted},
                         {"status", r.status},
                         {"message", r.message},
                         {"iterations", r.iterations},
                         {"evaluations", r.evaluations},
                         {"timing_ms", r.seconds * 1000.0}});
    }
    result.candidates = refined.candidates;
    nlohmann::json stage = stage_json("refine", refiner, result.candidates.front().evaluation.total,
                                      refined.seconds, evaluations);
    stage["candidates"] = reports;
    stages.push_back(stage);
  }

  nlohmann::json report = seed_result_to_json(result);
  report["scenario"] = scenario->name;
  report["seeder"] = o.seeder;
  report["seed"] = o.seed;
  report["options"] = options.to_json();
  report["refiner"] = refining ? nlohmann::json(refiner) : nlohmann::json("none");
  if (refining) report["refine_options"] = refine_options.to_json();
  report["stages"] = stages;
  report["seed_path"] = seed_path;
  emit_json(report, o.out);
  print_summary(o, *scenario, result, refining ? refiner : "", seed_cost);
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
  command->add_option("--set", o->settings,
                      "Seeder option name=value, refiner option refine.name=value (repeatable)");
  command
      ->add_option("--refine", o->refine,
                   "Refiner: none, nlopt (SLSQP), nlopt:LD_MMA, ..., ipopt (sprout list)")
      ->capture_default_str();
  command
      ->add_option("--refine-time-limit", o->refine_time_limit,
                   "Wall time per refined candidate, seconds (0: none)")
      ->capture_default_str();
  command
      ->add_option("--refine-evaluations", o->refine_evaluations,
                   "Evaluations per refined candidate")
      ->capture_default_str();
  command->add_option("--out", o->out, "Write the result JSON to this file (default stdout)");
  return {command, [o] { return run_plan(*o); }};
}

}  // namespace sprout::cli
