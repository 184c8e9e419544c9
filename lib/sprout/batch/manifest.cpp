#include "sprout/batch/manifest.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"

namespace sprout {
namespace {

using nlohmann::json;

bool is_blank_or_comment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

// Thrown inside one line's reading; becomes that entry's ManifestError.
struct LineError {
  std::string field, problem;
};

const std::string& string_field(const json& j, const char* name) {
  if (!j.is_string()) throw LineError{name, "must be a string, got " + j.dump()};
  return j.get_ref<const std::string&>();
}

std::uint64_t whole_field(const json& j, const char* name) {
  if (!j.is_number_unsigned()) {
    throw LineError{name, "must be a whole number >= 0, got " + j.dump()};
  }
  return j.get<std::uint64_t>();
}

double number_field(const json& j, const char* name) {
  if (!j.is_number()) throw LineError{name, "must be a number, got " + j.dump()};
  return j.get<double>();
}

std::string scenario_source(const std::string& scenario, const std::filesystem::path& folder) {
  static const std::vector<std::string> builtins = builtin_scenario_names();
  for (const auto& name : builtins) {
    if (name == scenario) return scenario;
  }
  std::filesystem::path file(scenario);
  if (file.is_relative()) file = folder / file;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    std::string names;
    for (const auto& n : builtins) names += (names.empty() ? "" : ", ") + n;
    throw LineError{"scenario", "'" + scenario + "' is neither a built-in scenario (" + names +
                                    ") nor a file (looked for '" + file.string() + "')"};
  }
  return file.lexically_normal().string();
}

BatchTask read_task(const std::string& text, const std::filesystem::path& folder,
                    ScenarioCheck check) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw LineError{"line", std::string("not valid JSON: ") + e.what()};
  }
  if (!j.is_object()) throw LineError{"line", "must be a JSON object, got " + j.dump()};
  BatchTask t;
  bool has_id = false, has_scenario = false;
  for (const auto& [name, value] : j.items()) {
    if (name == "id") {
      t.id = string_field(value, "id");
      if (!valid_task_id(t.id)) {
        throw LineError{"id", "'" + t.id + "' is not a file name of [A-Za-z0-9._-]"};
      }
      has_id = true;
    } else if (name == "scenario") {
      t.scenario = string_field(value, "scenario");
      has_scenario = true;
    } else if (name == "seeder") {
      t.seeder = string_field(value, "seeder");
    } else if (name == "refine") {
      t.refine = string_field(value, "refine");
    } else if (name == "seed") {
      t.seed = whole_field(value, "seed");
    } else if (name == "iterations") {
      t.iterations = whole_field(value, "iterations");
    } else if (name == "evaluations") {
      t.evaluations = whole_field(value, "evaluations");
    } else if (name == "threads") {
      t.threads = whole_field(value, "threads");
    } else if (name == "time_limit") {
      t.time_limit = number_field(value, "time_limit");
    } else if (name == "weights") {
      if (!value.is_object()) {
        throw LineError{"weights", "must be an object {\"term\": weight}, got " + value.dump()};
      }
      for (const auto& [term, weight] : value.items()) {
        if (!weight.is_number()) {
          throw LineError{"weights", "'" + term + "' must be a number, got " + weight.dump()};
        }
        t.weights.emplace_back(term, weight.get<double>());
      }
    } else if (name == "set") {
      if (!value.is_array()) {
        throw LineError{"set", "must be an array of \"name=value\" strings, got " + value.dump()};
      }
      for (const auto& s : value) t.settings.push_back(string_field(s, "set"));
    } else {
      throw LineError{name,
                      "unknown field (fields: id, scenario, seeder, seed, iterations, "
                      "evaluations, refine, weights, set, threads, time_limit)"};
    }
  }
  if (!has_id) throw LineError{"id", "is required"};
  if (!has_scenario) throw LineError{"scenario", "is required"};
  t.scenario_source =
      check == ScenarioCheck::files ? scenario_source(t.scenario, folder) : t.scenario;
  return t;
}

}  // namespace

bool valid_task_id(const std::string& id) {
  if (id.empty() || id == "." || id == "..") return false;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// The id of a line that is bad in another field, when it has a usable one.
std::string readable_id(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("id") || !j["id"].is_string()) return {};
  const std::string id = j["id"];
  return valid_task_id(id) ? id : std::string{};
}

Manifest parse_manifest(const std::string& text, const std::filesystem::path& folder,
                        ScenarioCheck check) {
  Manifest m;
  m.text = text;
  std::set<std::string> ids;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (is_blank_or_comment(line)) continue;
    ManifestEntry e;
    e.line = number;
    e.index = m.entries.size();
    e.key = "line@" + std::to_string(number);
    try {
      BatchTask t = read_task(line, folder, check);
      if (!ids.insert(t.id).second) {
        throw LineError{"id", "'" + t.id + "' is the id of an earlier line too"};
      }
      e.key = t.id;
      e.task = std::move(t);
    } catch (const LineError& error) {
      e.error = ManifestError{error.field, error.problem};
      if (const std::string id = readable_id(line); !id.empty() && error.field != "id") {
        if (ids.insert(id).second) e.key = id;
      }
    }
    m.entries.push_back(std::move(e));
  }
  return m;
}

Manifest read_manifest(const std::filesystem::path& file, ScenarioCheck check) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("manifest", "cannot read '" + file.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  return parse_manifest(text.str(), file.parent_path().empty() ? "." : file.parent_path(), check);
}

nlohmann::ordered_json task_to_json(const BatchTask& t) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["id"] = t.id;
  j["scenario"] = t.scenario;
  j["seeder"] = t.seeder;
  j["seed"] = t.seed;
  j["iterations"] = t.iterations;
  if (t.evaluations) j["evaluations"] = t.evaluations;
  j["refine"] = t.refine;
  if (t.threads) j["threads"] = t.threads;
  if (t.time_limit > 0) j["time_limit"] = t.time_limit;
  if (!t.weights.empty()) {
    nlohmann::ordered_json w = nlohmann::ordered_json::object();
    for (const auto& [term, weight] : t.weights) w[term] = weight;
    j["weights"] = w;
  }
  if (!t.settings.empty()) j["set"] = t.settings;
  return j;
}

const ManifestEntry* first_invalid(const Manifest& m) {
  for (const auto& e : m.entries) {
    if (e.error) return &e;
  }
  return nullptr;
}

}  // namespace sprout
