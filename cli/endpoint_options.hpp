#pragma once
// --start and --target on every command that takes a scenario (plan, eval, bench, validate,
// pareto): the scenario's start or target replaced from the command line, as "X,Y,Z" (z
// absolute) or "X,Y,agl=H" (H metres above the terrain, the scenario format's {"x","y","agl"}).
// The new point is checked exactly as a scenario file's start and target are; a message names
// the option (--start: (2000, 100, 300) is outside the bounds box).
#include <CLI/CLI.hpp>

#include <string>

#include "sprout/scenario/scenario.hpp"

namespace sprout::cli {

struct EndpointOptions {
  std::string start;   // empty: the scenario's
  std::string target;  // empty: the scenario's
};

void add_endpoint_options(CLI::App& command, EndpointOptions& options);

// The scenario with --start and --target applied (unchanged when neither is given). Throws
// InputError("--start" or "--target", ...) for text that is not X,Y,Z or X,Y,agl=H, and for a
// point the scenario's checks refuse.
void apply_endpoint_options(Scenario& scenario, const EndpointOptions& options);

// The scenario named on the command line (a file or a built-in) with them applied.
Scenario scenario_with_endpoints(const std::string& file_or_name, const EndpointOptions& options);

}  // namespace sprout::cli
