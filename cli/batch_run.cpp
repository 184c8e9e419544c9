// `sprout batch run MANIFEST --out DIR`: the manifest's tasks (all, a shard, one, or a Slurm
// array task's shard), each the plan `sprout plan` makes for the same options, its result JSON
// written whole into DIR/tasks/ with the task's record added. Tasks with a result already are
// skipped, so a rerun finishes what an interrupted or killed run left (docs/batch.md, "run").
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "batch_commands.hpp"
#include "batch_task.hpp"
#include "common_options.hpp"
#include "run_watch.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/base/parallel_for.hpp"
#include "sprout/batch/result_store.hpp"
#include "sprout/batch/task_selection.hpp"

namespace sprout::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RunOptions {
  std::string manifest, shard;
  std::optional<std::size_t> index;
  std::size_t jobs = 1;
  bool skip_invalid = false, retry_failed = false;
  CommonOptions common;  // --out DIR: the batch's folder
};

// ISO-8601 UTC to the millisecond: "2026-12-18T07:20:01.123Z".
std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[96];  // room for any int, as the compiler counts
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

json task_record(const ManifestEntry& e, const std::string& host, const std::string& start,
                 int exit_code, const std::string& reason) {
  json t = {{"id", e.task ? e.task->id : e.key},
            {"line", e.line},
            {"index", e.index},
            {"host", host},
            {"start", start},
            {"end", utc_now()},
            {"exit_code", exit_code},
            {"status", exit_code == 0 ? "done" : "failed"}};
  if (exit_code != 0) t["reason"] = reason;
  return t;
}

// "line 3: seeder", or "line 3" for a line that is no JSON object (it has no fields).
std::string where(const ManifestEntry& e) {
  const std::string line = "line " + std::to_string(e.line);
  return e.error->field == "line" ? line : line + ": " + e.error->field;
}

// The tasks this process runs: --index, --shard, a Slurm array task's shard, or all.
TaskRange selected(const RunOptions& o, std::size_t tasks) {
  if (o.index && !o.shard.empty()) throw InputError("--index", "and --shard exclude each other");
  if (o.index) {
    if (*o.index >= tasks) {
      throw InputError("--index", std::to_string(*o.index) + " is not below the manifest's " +
                                      std::to_string(tasks) + " tasks (it counts from 0)");
    }
    return {*o.index, *o.index + 1};
  }
  if (!o.shard.empty()) return shard_range(tasks, parse_shard(o.shard));
  if (const auto shard = shard_from_slurm([](const char* name) { return std::getenv(name); })) {
    return shard_range(tasks, *shard);
  }
  return {0, tasks};
}

// DIR/manifest.jsonl: this manifest, copied when absent; another one there is refused, since
// the results in DIR belong to it.
void claim_folder(const fs::path& dir, const Manifest& manifest) {
  std::error_code ec;
  fs::create_directories(batch_tasks_folder(dir), ec);
  if (ec) throw InputError("--out", "cannot create '" + dir.string() + "/tasks': " + ec.message());
  const fs::path copy = batch_manifest_file(dir);
  if (fs::exists(copy, ec)) {
    const Manifest there = read_manifest(copy, ScenarioCheck::none);
    if (there.text != manifest.text) {
      throw InputError("--out", "'" + copy.string() +
                                    "' holds another manifest: its results are not this one's "
                                    "(give another --out)");
    }
    return;
  }
  write_file_whole(copy, manifest.text);
}

int run(const RunOptions& o) {
  if (o.common.out.empty() || o.common.out == "-") {
    throw InputError("--out", "names the batch's folder, and is required");
  }
  if (o.jobs > 256) throw InputError("--jobs", "must be between 0 (one per core) and 256");
  Manifest manifest = read_manifest(o.manifest);
  const TaskRange range = selected(o, manifest.entries.size());
  // Everything is checked before anything runs: a bad line costs no task and no file.
  ScenarioCache scenarios;
  load_task_scenarios(manifest, scenarios);
  check_task_plans(manifest, scenarios);
  if (const ManifestEntry* bad = first_invalid(manifest); bad && !o.skip_invalid) {
    throw InputError(o.manifest + " " + where(*bad), bad->error->problem);
  }
  const fs::path dir(o.common.out);
  claim_folder(dir, manifest);
  const std::string host = host_name();
  remove_stale_temporaries(batch_tasks_folder(dir), host);

  std::vector<const ManifestEntry*> pending;
  std::size_t present = 0, invalid = 0;
  for (std::size_t i = range.first; i < range.last; ++i) {
    const ManifestEntry& e = manifest.entries[i];
    const auto state = read_stored_result(batch_result_file(dir, e.key)).state;
    const bool rerun = state == StoredResult::State::missing ||
                       (o.retry_failed && state == StoredResult::State::failed);
    if (!rerun) {
      ++present;
    } else if (e.error) {
      // --skip-invalid: recorded as failed, with the reason the manifest check gave.
      const std::string start = utc_now();
      json record = {{"task", task_record(e, host, start, 2, where(e) + ": " + e.error->problem)}};
      write_file_whole(batch_result_file(dir, e.key), record.dump(2) + "\n");
      ++invalid;
    } else {
      pending.push_back(&e);
    }
  }

  const std::size_t cores = available_cores();  // a Slurm allocation's, not the node's
  const std::size_t jobs = std::max<std::size_t>(
      1, std::min(o.jobs == 0 ? cores : o.jobs, std::max<std::size_t>(1, pending.size())));
  const std::size_t threads = std::max<std::size_t>(1, cores / jobs);
  std::atomic<std::size_t> next{0}, done{0}, failed{0};
  std::mutex prepare_mutex;
  RunWatch watch(o.common);
  RunControl& control = watch.control();
  const auto work = [&] {
    for (std::size_t k; (k = next++) < pending.size() && !control.stop_requested();) {
      const ManifestEntry& e = *pending[k];
      control.report_task(e.key, k, pending.size());
      const std::string start = utc_now();
      int code = 0;
      std::string reason;
      json result;
      try {
        std::optional<PreparedPlan> prepared;
        {
          // Plugins and registries are the process's: one task sets up at a time.
          const std::lock_guard<std::mutex> lock(prepare_mutex);
          prepared.emplace(prepare_plan(task_plan_job(*e.task, scenarios, threads)));
        }
        const PlanResult plan = run_prepared_plan(*prepared, &control, prepared->setup.time_limit);
        if (plan.interrupted) continue;  // cut short: no result, a rerun makes it
        result = prepared_plan_report(*prepared, plan);
        if (!plan.found()) {
          code = 1;
          reason = plan.failure_reason();
        }
      } catch (const InputError& error) {
        code = 2;
        reason = error.what();
      } catch (const std::exception& error) {
        code = 3;
        reason = std::string("internal error: ") + error.what();
      }
      if (!result.is_object()) result = json::object();
      result["task"] = task_record(e, host, start, code, reason);
      write_file_whole(batch_result_file(dir, e.key), result.dump(2) + "\n");
      ++(code == 0 ? done : failed);
    }
  };
  watch.run([&] {
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> errors(jobs);
    for (std::size_t j = 0; j < jobs; ++j) {
      workers.emplace_back([&, j] {
        try {
          work();
        } catch (...) {
          errors[j] = std::current_exception();
          control.request_stop();  // a result that cannot be written stops the batch
        }
      });
    }
    for (auto& w : workers) w.join();
    for (const auto& error : errors) {
      if (error) std::rethrow_exception(error);
    }
  });
  summary_stream(o.common) << "batch: " << (range.last - range.first) << " task(s) of "
                           << manifest.entries.size() << ": " << done << " done, " << failed
                           << " failed, " << invalid << " invalid, " << present << " already there"
                           << (watch.signal() ? ", the rest left for a rerun (interrupted)" : "")
                           << "\n";
  return watch.exit_code(0);
}

}  // namespace

Command add_batch_run_command(CLI::App& batch) {
  auto o = std::make_shared<RunOptions>();
  auto* c = batch.add_subcommand(
      "run", "Run a manifest's tasks (all, a shard or one) into a folder; a rerun resumes");
  c->add_option("manifest", o->manifest, "The manifest: JSON lines, one task a line")->required();
  c->add_option("--shard", o->shard,
                "I/N: the I-th (from 0) of N contiguous blocks of the tasks (default: all, or "
                "the Slurm array task's block)");
  c->add_option("--index", o->index, "Only task K (from 0, blank and # lines not counted)");
  c->add_option("--jobs", o->jobs, "Tasks run at once (0: one per core)")->capture_default_str();
  c->add_flag("--skip-invalid", o->skip_invalid,
              "Record bad manifest lines as failed tasks and run the rest (default: refuse)");
  c->add_flag("--retry-failed", o->retry_failed, "Run the tasks recorded as failed again too");
  // The common options that mean something here (common_options.hpp): no --json, no --plugin.
  c->add_option("--out", o->common.out,
                "The batch's folder: manifest.jsonl and tasks/<id>.json (required)");
  c->add_flag("--quiet,-q", o->common.quiet, "No summary or progress on stderr");
  c->add_flag("--progress", o->common.progress,
              "Show progress on stderr even when it is not a terminal");
  return {c, [o] { return run(*o); }};
}

}  // namespace sprout::cli
