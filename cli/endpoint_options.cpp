#include "endpoint_options.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "finite_number.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/scenario/scenario_endpoints.hpp"

namespace sprout::cli {
namespace {

constexpr const char* kEndpointForm =
    "expects X,Y,Z (z absolute) or X,Y,agl=H (H metres above the terrain)";

double endpoint_number(const std::string& text, const std::string& option) {
  return parse_finite_number(text, option);
}

std::optional<EndpointPlacement> parse_endpoint(const std::string& text,
                                                const std::string& option) {
  if (text.empty()) return std::nullopt;
  std::vector<std::string> parts{""};
  for (char c : text) {
    if (c == ',') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  if (parts.size() != 3) {
    throw InputError(option, std::string(kEndpointForm) + ", got '" + text + "'");
  }
  EndpointPlacement p;
  p.x = endpoint_number(parts[0], option);
  p.y = endpoint_number(parts[1], option);
  const std::string agl = "agl=";
  p.above_ground = parts[2].rfind(agl, 0) == 0;
  p.height = endpoint_number(p.above_ground ? parts[2].substr(agl.size()) : parts[2], option);
  return p;
}

}  // namespace

void add_endpoint_options(CLI::App& command, EndpointOptions& o) {
  command.add_option("--start", o.start,
                     "X,Y,Z or X,Y,agl=H: the start instead of the scenario's (agl: H m above "
                     "the terrain)");
  command.add_option("--target", o.target,
                     "X,Y,Z or X,Y,agl=H: the target instead of the scenario's (agl: H m above "
                     "the terrain)");
}

void apply_endpoint_options(Scenario& scenario, const EndpointOptions& o) {
  const auto start = parse_endpoint(o.start, "--start");
  const auto target = parse_endpoint(o.target, "--target");
  if (!start && !target) return;
  try {
    move_endpoints(scenario, start, target);
  } catch (const InputError& e) {
    // The library names the scenario's fields; name the option the user typed. "target: must
    // differ from start" is the --start's fault when only --start was given.
    if (e.field() == "start") throw InputError("--start", e.problem());
    const std::string same = "must differ from start";
    if (e.field() == "target" && !target && e.problem().rfind(same, 0) == 0) {
      throw InputError("--start", "must differ from the target" + e.problem().substr(same.size()));
    }
    if (e.field() == "target") throw InputError("--target", e.problem());
    throw;
  }
}

Scenario scenario_with_endpoints(const std::string& file_or_name, const EndpointOptions& o) {
  Scenario s = resolve_scenario(file_or_name);
  apply_endpoint_options(s, o);
  return s;
}

}  // namespace sprout::cli
