#pragma once
// The manifest of a batch (docs/batch.md, "The manifest"): JSON lines, one task per line; blank
// lines and lines whose first non-blank character is '#' are not tasks. Each task is one
// `sprout plan` run by its fields:
//   id          string, required, unique, [A-Za-z0-9._-]+ (it names the task's result file)
//   scenario    string, required: a built-in name or a file, relative to the manifest's folder
//   seeder, refine           strings (sprout plan's --seeder, --refine; defaults the same)
//   seed, iterations, evaluations, threads   whole numbers (the same options)
//   time_limit  number, seconds
//   weights     object {"term": weight} (--weight term=weight)
//   set         array of "name=value" strings (--set)
// Reading checks what a line alone shows (JSON, types, unknown fields, ids, that a scenario file
// exists); the names of seeders, refiners, options and cost terms are checked by preparing each
// task's plan (the front end's job), which reports through ManifestEntry::error too.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sprout {

struct BatchTask {
  std::string id;
  std::string scenario;         // as written
  std::string scenario_source;  // what to load: the built-in name, or the file's path
  std::string seeder = "mspgpp";
  std::string refine = "nlopt";
  std::uint64_t seed = 1;
  std::size_t iterations = 200;
  std::size_t evaluations = 0;
  std::size_t threads = 0;  // 0: the batch decides (cores / jobs)
  double time_limit = 0;
  std::vector<std::pair<std::string, double>> weights;  // by term name
  std::vector<std::string> settings;                    // "set"
};

// Why a line is not a task: its field ("id", "seeder", ...; "line" when it is not a JSON object).
struct ManifestError {
  std::string field, problem;
};

// One task line: its task, or why it is none.
struct ManifestEntry {
  std::size_t line = 0;   // 1-based line of the file
  std::size_t index = 0;  // 0-based among the task lines: what --index and --shard count
  // The name of its result file (without ".json"): the id, also of a line bad otherwise, or
  // "line@N" for a line without a usable id or with one an earlier line has (no id holds '@',
  // so the two never meet).
  std::string key;
  std::optional<BatchTask> task;
  std::optional<ManifestError> error;
};

struct Manifest {
  std::string text;  // the file as read
  std::vector<ManifestEntry> entries;
};

// How scenarios are read: checked (a built-in name, or a file that exists, relative to the
// manifest's folder), or taken as written. A batch folder's copy of its manifest is read the
// second way (status, merge): its relative paths are the original's, not the copy's.
enum class ScenarioCheck { files, none };

// The file's lines; throws InputError("manifest", ...) when it cannot be read.
Manifest read_manifest(const std::filesystem::path& file,
                       ScenarioCheck check = ScenarioCheck::files);
// The text's lines, scenario files relative to `folder`.
Manifest parse_manifest(const std::string& text, const std::filesystem::path& folder,
                        ScenarioCheck check = ScenarioCheck::files);

// The id rule: [A-Za-z0-9._-]+, and not "." or "..".
bool valid_task_id(const std::string& id);

// A task as its manifest line: every field, in a fixed order (what `sprout batch make` writes).
nlohmann::ordered_json task_to_json(const BatchTask& task);

// The first entry with an error, or null.
const ManifestEntry* first_invalid(const Manifest& manifest);

}  // namespace sprout
