#pragma once
// Reading and writing scenarios as JSON (format: docs/scenario-format.md), and the built-in ones.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "sprout/scenario/scenario.hpp"

namespace sprout {

// Parses, builds (terrain, radii) and validates. Relative terrain file names are resolved
// against base_dir. Throws InputError naming the field on any problem.
Scenario parse_scenario(const nlohmann::json& document, const std::filesystem::path& base_dir);
// Parses JSON text, then as parse_scenario. Malformed JSON is an InputError naming `source` (the
// file name), line and column.
Scenario parse_scenario_text(const std::string& text, const std::string& source,
                             const std::filesystem::path& base_dir);
// Reads a scenario file (at most 16 MB) and parses it with parse_scenario_text; the scenario is
// named after the file unless it has a name.
Scenario load_scenario_file(const std::filesystem::path& file);

// The names of the built-in scenarios ("paper": Tables 1-2 of the paper over generated hills).
std::vector<std::string> builtin_scenario_names();
// The JSON document of a built-in scenario (the same text as examples/scenarios/<name>.json).
nlohmann::json builtin_scenario_document(const std::string& name);
// A file path, or the name of a built-in scenario. An existing file wins over a built-in name.
Scenario resolve_scenario(const std::string& file_or_name);

// The most waypoints N of a path (evaluation.samples), in a file or as an override.
inline constexpr std::size_t kMaxSamples = 100000;

// The scenario with N = samples waypoints per path, overriding its file; throws
// InputError("samples", ...) outside [2, kMaxSamples].
void override_samples(Scenario& scenario, std::size_t samples);

// The scenario as a complete JSON document (every field, defaults written out).
nlohmann::json scenario_to_json(const Scenario& scenario);

}  // namespace sprout
