#include "library_words.hpp"

#include <map>
#include <string>

#include "sprout/pipeline/plan_setup.hpp"

namespace sprout::cli {
namespace {

const std::map<std::string, std::string>& option_of_field() {
  static const std::map<std::string, std::string> options = {
      {"iterations", "--iterations"}, {"candidates", "--candidates"},
      {"degree", "--degree"},         {"control_points", "--control-points"},
      {"time_limit", "--time-limit"}, {"refine_time_limit", "--refine-time-limit"},
      {"threads", "--threads"},       {"samples", "--samples"},
      {"seeder_options", "--set"},    {"refiner_options", "--set"},
      {"seeder", "--seeder"},         {"refiner", "--refine"},
      {"plugin", "--plugin"},         {"thin", "--thin"},
  };
  return options;
}

bool is_time_limit(const std::string& field) {
  return field == "time_limit" || field == "refine_time_limit";
}

// A setting named as the user wrote it: "seeder_options.swarm" (a plan's) and "options.swarm"
// (one component's, as bench sets it) are `--set swarm`; "refiner_options.xtol_rel" is
// `--set refine.xtol_rel`, the refiner's being written with "refine.".
std::string option_setting_field(const std::string& field) {
  if (field == "options") return "--set";
  const std::pair<const char*, const char*> members[] = {
      {"seeder_options.", ""}, {"refiner_options.", "refine."}, {"options.", ""}};
  for (const auto& [member, written] : members) {
    const std::string prefix = member;
    if (field.rfind(prefix, 0) == 0)
      return std::string("--set ") + written + field.substr(prefix.size());
  }
  return "";
}

}  // namespace

InputError in_cli_words(const InputError& error) {
  const std::string& field = error.field();
  if (const std::string set = option_setting_field(field); !set.empty()) {
    return InputError(set, error.problem());
  }
  const auto found = option_of_field().find(field);
  if (found == option_of_field().end()) return error;
  const std::string& option = found->second;
  if (is_time_limit(field)) return InputError(option, "must be between 0 (none) and 1e6 seconds");
  const auto* setting = dynamic_cast<const SettingError*>(&error);
  if (field == "refiner_options" && setting && error.problem().rfind("need a refiner", 0) == 0) {
    return InputError(option, "'" + setting->setting() + "' needs a refiner (--refine is none)");
  }
  return InputError(option, error.problem());
}

}  // namespace sprout::cli
