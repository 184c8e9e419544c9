#pragma once
// What the scenario suites share: parsing a document from text, the one-hill terrain a small
// scenario asks for, and the refusal check (an InputError naming the dotted field, and words its
// message must contain).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "input_error_checks.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/scenario/terrain_sources.hpp"
#include "test_support.hpp"

namespace sprout::test {

// The one-hill terrain that a scenario's 10 m box with cell_size 10 and `hills: 1` asks for.
inline HeightField one_hill_terrain(std::uint64_t seed, double max_height) {
  SyntheticTerrainSpec spec;
  spec.x_min = 0;
  spec.x_max = 10;
  spec.y_min = 0;
  spec.y_max = 10;
  spec.seed = seed;
  spec.cell_size = 10;
  spec.hills = 1;
  spec.max_height = max_height;
  return make_synthetic_terrain(spec);
}

inline Scenario parse_text(const std::string& text, const std::filesystem::path& base = ".") {
  return parse_scenario(nlohmann::json::parse(text), base);
}

// One entry of the scenario refusal catalogue: the document, the field the error must name and
// words its message must contain.
struct ScenarioRefusal {
  const char* document;
  const char* field;
  std::vector<std::string> words;
};

inline void check_refused(const nlohmann::json& document, const std::string& field,
                          const std::vector<std::string>& words,
                          const std::filesystem::path& base = ".") {
  // The message names the field too, not only InputError::field().
  std::vector<std::string> expected = words;
  expected.insert(expected.begin(), field);
  check_input_error([&] { parse_scenario(document, base); }, field, expected);
}

inline void check_catalogue(const std::vector<ScenarioRefusal>& cases) {
  for (const auto& c : cases) {
    CAPTURE(c.document);
    check_refused(nlohmann::json::parse(c.document), c.field, c.words);
  }
}

}  // namespace sprout::test
