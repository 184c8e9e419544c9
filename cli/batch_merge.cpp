// `sprout batch merge DIR --out table.csv [--json table.json] [--ompl-log FILE]`: a batch's
// results as one table, a row per task in manifest order, and a summary per scenario and
// configuration by bench's statistics; with --ompl-log, OMPL's benchmark log for
// ompl_benchmark_statistics (docs/batch.md, "merge").
#include <iostream>

#include "batch_commands.hpp"
#include "output.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/base/version.hpp"
#include "sprout/batch/merge_table.hpp"
#include "sprout/batch/ompl_log.hpp"
#include "sprout/batch/result_store.hpp"

namespace sprout::cli {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::string dir, out = "-", json, ompl_log;
  bool quiet = false;
};

std::string scenario_file_part(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out.empty() ? "scenario" : out;
}

std::string date_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &tm);
  return text;
}

// The log of each scenario: FILE itself for one, FILE's stem + "-<scenario>" + its extension
// for several (ompl_benchmark_statistics reads one experiment per file).
std::vector<OutputFile> ompl_files(const MergeTable& table, const std::string& file) {
  const auto experiments = ompl_experiments(table);
  const OmplLogHeader header{kVersion, host_name(), date_now()};
  std::vector<OutputFile> files;
  for (const auto& scenario : experiments) {
    std::string path = file;
    if (experiments.size() > 1) {
      const fs::path p(file);
      path = (p.parent_path() /
              (p.stem().string() + "-" + scenario_file_part(scenario) + p.extension().string()))
                 .string();
    }
    files.push_back({"--ompl-log", path, ompl_log(table, scenario, header)});
  }
  return files;
}

int run(const MergeOptions& o) {
  const auto file = batch_manifest_file(o.dir);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw InputError("DIR", "'" + o.dir + "' holds no manifest.jsonl: is it a batch's --out?");
  }
  if (o.ompl_log == "-") throw InputError("--ompl-log", "names a file (one per scenario)");
  if (o.json == "-" && (o.out.empty() || o.out == "-")) {
    throw InputError("--json",
                     "'-' is stdout, which already holds the CSV table (give --out FILE)");
  }
  std::vector<OutputFile> files = {{"--out", o.out, ""}};
  if (!o.json.empty()) files.push_back({"--json", o.json, ""});
  check_output_paths(files);

  const MergeTable table = merge_results(read_manifest(file, ScenarioCheck::none), o.dir);
  files[0].text = merge_csv(table);
  if (!o.json.empty()) files[1].text = merge_json(table).dump(1) + "\n";
  if (!o.ompl_log.empty()) {
    for (auto& f : ompl_files(table, o.ompl_log)) files.push_back(std::move(f));
    check_output_paths(files);
  }
  write_files_atomically(files);
  if (!o.quiet) {
    std::cerr << "merge: " << table.rows.size() << " tasks: " << table.done << " done, "
              << table.failed << " failed, " << table.missing << " missing; "
              << table.summaries.size() << " summaries\n";
  }
  return 0;
}

}  // namespace

Command add_batch_merge_command(CLI::App& batch) {
  auto o = std::make_shared<MergeOptions>();
  auto* c = batch.add_subcommand(
      "merge", "Merge a batch's results: a CSV row per task, summaries, OMPL's benchmark log");
  c->add_option("dir", o->dir, "The batch's folder (its run's --out)")->required();
  c->add_option("--out", o->out, "The CSV table (default, or -: stdout)")->capture_default_str();
  c->add_option("--json", o->json,
                "Also write rows and summaries as JSON to this file (-: stdout)");
  c->add_option("--ompl-log", o->ompl_log,
                "Also write OMPL's benchmark log (one file per scenario) for "
                "ompl_benchmark_statistics");
  c->add_flag("--quiet,-q", o->quiet, "No summary line on stderr");
  return {c, [o] { return run(*o); }};
}

}  // namespace sprout::cli
