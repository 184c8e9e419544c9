// `sprout batch status DIR`: the tasks of DIR/manifest.jsonl counted done, failed and missing;
// exit 0 when every task is done, 1 otherwise (docs/batch.md, "status").
#include <iostream>

#include "batch_commands.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/batch/batch_status.hpp"
#include "sprout/batch/result_store.hpp"

namespace sprout::cli {
namespace {

struct StatusOptions {
  std::string dir;
  bool json = false;
  std::size_t list = 20;
};

// At most `limit` keys, then how many more.
std::string bounded(const std::vector<std::string>& keys, std::size_t limit) {
  std::string text;
  for (std::size_t i = 0; i < keys.size() && i < limit; ++i) text += (i ? " " : "") + keys[i];
  if (keys.size() > limit) text += " ... and " + std::to_string(keys.size() - limit) + " more";
  return text;
}

int run(const StatusOptions& o) {
  const auto file = batch_manifest_file(o.dir);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError("DIR", "'" + o.dir + "' holds no manifest.jsonl: is it a batch's --out?");
  }
  const BatchStatus s = batch_status(read_manifest(file, ScenarioCheck::none), o.dir);
  if (o.json) {
    const nlohmann::json j = {{"tasks", s.tasks},
                              {"done", s.done},
                              {"failed", s.failed},
                              {"missing", s.missing},
                              {"failed_ids", s.failed_keys},
                              {"missing_ids", s.missing_keys}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << s.tasks << " tasks: " << s.done << " done, " << s.failed << " failed, "
              << s.missing << " missing\n";
    if (s.failed) std::cout << "failed: " << bounded(s.failed_keys, o.list) << "\n";
    if (s.missing) std::cout << "missing: " << bounded(s.missing_keys, o.list) << "\n";
  }
  return s.complete() ? 0 : 1;
}

}  // namespace

Command add_batch_status_command(CLI::App& batch) {
  auto o = std::make_shared<StatusOptions>();
  auto* c = batch.add_subcommand(
      "status", "Count a batch's tasks done, failed and missing (exit 0: all done, else 1)");
  c->add_option("dir", o->dir, "The batch's folder (its run's --out)")->required();
  c->add_flag("--json", o->json, "Print the counts and every failed and missing id as JSON");
  c->add_option("--list", o->list, "How many failed and missing ids to list (text)")
      ->capture_default_str();
  return {c, [o] { return run(*o); }};
}

}  // namespace sprout::cli
