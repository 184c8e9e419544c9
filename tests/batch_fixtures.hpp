#pragma once
// Small manifests for the `sprout batch` tests: cheap tasks on the paper scenario.
#include <algorithm>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "scenario_fixtures.hpp"

namespace sprout::test {

// One manifest line.
inline std::string task_line(const std::string& id, const std::string& seeder, int seed,
                             int iterations = 5, const std::string& refine = "none",
                             const std::string& scenario = "paper") {
  return json{{"id", id},     {"scenario", scenario},     {"seeder", seeder},
              {"seed", seed}, {"iterations", iterations}, {"refine", refine}}
             .dump() +
         "\n";
}

// The paper scenario with the target walled in by threats: every plan of it fails (exit 1).
inline std::string write_walled_scenario(const TempDir& dir) {
  json walled = parse_json(read_text(SPROUT_SOURCE_DIR "/examples/scenarios/paper.json"));
  walled["threats"] = walled_in_threats();
  walled["name"] = "walled";
  return dir.write("walled.json", walled.dump()).string();
}

// The results in DIR/tasks, by file name.
inline std::vector<std::string> result_files(const std::filesystem::path& out) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(out / "tasks")) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The CSV without its "seconds" column: what must not depend on how the batch ran.
inline std::string without_seconds(const std::string& csv) {
  std::string out;
  std::size_t column = std::string::npos;
  for (const auto& line : lines_of(csv)) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        fields.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    fields.push_back(field);
    if (column == std::string::npos) {
      column = static_cast<std::size_t>(std::find(fields.begin(), fields.end(), "seconds") -
                                        fields.begin());
      REQUIRE(column < fields.size());
    }
    fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(column));
    for (std::size_t i = 0; i < fields.size(); ++i) out += (i ? "," : "") + fields[i];
    out += "\n";
  }
  return out;
}

}  // namespace sprout::test
