#pragma once
// The folder of a batch (docs/batch.md, "The output folder"): DIR/manifest.jsonl, the manifest the
// results belong to, and DIR/tasks/<key>.json, one result per task. Every file appears whole or
// not at all: it is written to a temporary sibling (a name no result has: ".<key>.json.tmp-...")
// and renamed into place, so a process killed at any instant, even by SIGKILL, leaves either the
// complete file or none. A result cut short by a lost node (written but not yet on disk when
// the machine died) does not parse and so counts as missing: the rerun makes it again.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace sprout {

std::filesystem::path batch_manifest_file(const std::filesystem::path& folder);
std::filesystem::path batch_tasks_folder(const std::filesystem::path& folder);
std::filesystem::path batch_result_file(const std::filesystem::path& folder,
                                        const std::string& key);

// Writes `text` to `file` through a temporary sibling and a rename; throws InputError(option,
// ...) when it cannot (the temporary is removed).
void write_file_whole(const std::filesystem::path& file, const std::string& text,
                      const std::string& option = "--out");

// A task's stored result, as far as a rerun or a merge cares.
struct StoredResult {
  enum class State { missing, done, failed };
  State state = State::missing;
  nlohmann::json document;  // the whole result; null when missing
};

// missing also when the file does not parse or has no "task" object with a "status" of "done" or
// "failed" (a file from something else, or cut short): such a task is run again.
StoredResult read_stored_result(const std::filesystem::path& file);

// Removes temporaries in `tasks_folder` left by processes of this host that no longer run (a
// process killed by SIGKILL cannot remove its own). Those of running processes, here or on
// another host sharing the folder, are kept.
void remove_stale_temporaries(const std::filesystem::path& tasks_folder, const std::string& host);

// This machine's name (gethostname), "localhost" when it has none.
std::string host_name();

}  // namespace sprout
