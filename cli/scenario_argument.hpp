#pragma once
// SCENARIO on the command line: a file, or the name of a built-in scenario.
#include <CLI/CLI.hpp>

#include <string>

namespace sprout::cli {

inline CLI::Option* add_scenario_argument(CLI::App& command, std::string& value) {
  return command.add_option("scenario", value, "Scenario JSON file, or a built-in name (paper)")
      ->default_val("paper");
}

}  // namespace sprout::cli
