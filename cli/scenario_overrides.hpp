#pragma once
// Options that change the scenario from the command line, for plan and eval: the weights b1..b4
// of eq. 12 (--weights 1,1,2,5 or --weight threat=2, by term name) and the number of waypoints
// N (--samples), the start and the target (--start, --target: endpoint_options.hpp). They
// override the scenario file; the result JSON records the weights used.
// --plugin libraries add their cost terms to the objective first, so --weight can set theirs too.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "endpoint_options.hpp"
#include "sprout/objective/objective.hpp"

namespace sprout::cli {

struct ScenarioOverrides {
  std::vector<std::string> weight;   // name=value, repeatable
  std::string weights;               // b1,b2,b3,b4
  std::size_t samples = 0;           // 0: the scenario's
  EndpointOptions endpoints;         // --start, --target
  std::vector<std::string> plugins;  // the common --plugin FILE (common_options.hpp)
};

void add_scenario_overrides(CLI::App& command, ScenarioOverrides& overrides);

// The scenario named on the command line (a file or a built-in) with --samples, --start and
// --target applied.
std::shared_ptr<const Scenario> load_scenario(const std::string& file_or_name,
                                              const ScenarioOverrides& overrides);

// The objective over that scenario with the plugins' cost terms, and --weights, then --weight,
// applied. Throws InputError naming the option for an unknown term or a bad weight.
std::shared_ptr<Objective> make_objective(std::shared_ptr<const Scenario> scenario,
                                          const ScenarioOverrides& overrides);

}  // namespace sprout::cli
