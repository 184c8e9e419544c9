#include "sprout/pipeline/plan_setup.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

namespace sprout {
namespace {

constexpr std::string_view kRefinePrefix = "refine.";

void validate_time_limit(double seconds, const char* field) {
  // NaN fails the first test too.
  if (!(seconds >= 0)) throw InputError(field, "must be >= 0 (0: none)");
  if (seconds > kMaxTimeLimit) throw InputError(field, "must be at most 1e6 seconds");
}

// The setting into the component's values, its errors named by the member that holds it.
void apply(OptionValues& values, const OptionSetting& s, const std::string& member) {
  if (s.name.empty()) {
    throw SettingError(member, "expected name=value, got '" + s.value + "'", s.written);
  }
  try {
    values.set(s.name, s.value);
  } catch (const InputError& e) {
    throw SettingError(member + "." + s.name, e.problem(), s.written);
  }
}

}  // namespace

std::string resolve_refiner_alias(const std::string& name) {
  return name == "nlopt" ? "nlopt:LD_SLSQP" : name;
}

std::vector<std::string> refiner_aliases() {
  return {"none", "nlopt"};
}

void PlanSetup::add_setting(const std::string& assignment) {
  const bool to_refiner = assignment.rfind(kRefinePrefix, 0) == 0;
  const std::string rest = to_refiner ? assignment.substr(kRefinePrefix.size()) : assignment;
  const auto eq = rest.find('=');
  OptionSetting setting;
  setting.target = to_refiner ? OptionSetting::Target::refiner : OptionSetting::Target::seeder;
  setting.written = assignment;
  if (eq == std::string::npos || eq == 0) {
    setting.value = rest;
  } else {
    setting.name = rest.substr(0, eq);
    setting.value = rest.substr(eq + 1);
  }
  options.push_back(std::move(setting));
}

void PlanSetup::set_seeder_option(std::string name, std::string value) {
  options.push_back({OptionSetting::Target::seeder, std::move(name), std::move(value), ""});
}

void PlanSetup::set_refiner_option(std::string name, std::string value) {
  options.push_back({OptionSetting::Target::refiner, std::move(name), std::move(value), ""});
}

std::string PlanSetup::refiner_method() const {
  return refining() ? resolve_refiner_alias(refiner) : "none";
}

void validate_iterations(std::size_t iterations) {
  if (iterations < 1 || iterations > kMaxIterations) {
    throw InputError("iterations", "must be between 1 and " + std::to_string(kMaxIterations));
  }
}

void validate_spline(std::size_t control_points, int degree) {
  if (degree < 1 || degree > kMaxDegree) {
    throw InputError("degree", "must be between 1 and " + std::to_string(kMaxDegree));
  }
  // A clamped B-spline of degree p needs p + 1 control points, and a path at least 3.
  const std::size_t fewest = std::max<std::size_t>(3, static_cast<std::size_t>(degree) + 1);
  if (control_points < fewest || control_points > kMaxControlPoints) {
    throw InputError("control_points", "must be between " + std::to_string(fewest) + " and " +
                                           std::to_string(kMaxControlPoints) + " for degree " +
                                           std::to_string(degree));
  }
}

void validate_threads(std::size_t threads) {
  if (threads > kMaxRefineThreads) {
    throw InputError("threads",
                     "must be between 0 (one per core) and " + std::to_string(kMaxRefineThreads));
  }
}

void PlanSetup::validate() const {
  validate_iterations(iterations);
  if (candidates < 1 || candidates > kMaxCandidates) {
    throw InputError("candidates", "must be between 1 and " + std::to_string(kMaxCandidates));
  }
  validate_spline(control_points, degree);
  validate_time_limit(time_limit, "time_limit");
  validate_time_limit(refine_time_limit, "refine_time_limit");
  if (!(refine_within >= 0 && std::isfinite(refine_within))) {
    throw InputError("refine_within", "must be a finite number >= 0 (0: refine every candidate)");
  }
  validate_threads(threads);
}

PlanAssembly build_plan(const PlanSetup& setup, const SeederRegistry& seeders,
                        const RefinerRegistry& refiners) {
  PlanAssembly out;
  out.refiner_method = setup.refiner_method();
  out.seeder_options = seeders.default_options(setup.seeder);
  if (setup.refining()) out.refiner_options = refiners.default_options(out.refiner_method);
  for (const auto& s : setup.options) {
    if (s.target == OptionSetting::Target::seeder) {
      apply(out.seeder_options, s, "seeder_options");
    } else if (!setup.refining()) {
      throw SettingError("refiner_options", "need a refiner (refiner is 'none')", s.written);
    } else {
      apply(out.refiner_options, s, "refiner_options");
    }
  }
  out.seeder = seeders.create(setup.seeder, out.seeder_options);
  if (setup.refining()) out.refiner = refiners.create(out.refiner_method, out.refiner_options);
  out.spline = {setup.control_points, setup.degree};
  out.request.seeding = {setup.seed, {setup.iterations, setup.evaluations, 0}, setup.candidates};
  out.request.refine_budget = {setup.refine_evaluations, 0, setup.refine_time_limit,
                               setup.refine_within};
  out.request.shortcut_evaluations = setup.shortcut_evaluations;
  out.request.polish_evaluations = setup.polish_evaluations;
  out.request.time_limit = setup.time_limit;
  out.request.threads = setup.threads;
  return out;
}

}  // namespace sprout
