#pragma once
// The options every command takes, defined once so that they are spelled, parsed and documented
// alike (docs/cli.md, "Common options"): --quiet, --json, --out, --plugin and --progress. Each
// command says
// what its --out names (a file, or a folder for bench and pareto) and what its JSON is; the
// meaning of each option is the same everywhere:
//   --quiet  no summary or progress on stderr (errors are still printed);
//   --json   the command's result as JSON on stdout (also when --out writes a file);
//   --out    where the result goes ("-" is stdout for a file);
//   --plugin shared libraries that add cost terms and seeders (plugin_options.hpp);
//   --progress a progress line on stderr even when it is not a terminal (run_watch.hpp).
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace sprout::cli {

struct CommonOptions {
  bool quiet = false;
  bool json = false;
  std::string out;
  std::vector<std::string> plugins;
  bool progress = false;

  // --out names a file (not stdout).
  bool out_is_file() const { return !out.empty() && out != "-"; }
  // The result JSON goes to stdout: with --json, or when --out names no file.
  bool json_on_stdout() const { return json || !out_is_file(); }
};

// What --out and --json mean for one command, for its --help.
struct CommonOptionHelp {
  std::string out;   // e.g. "Write the result JSON to this file (- or none: stdout)"
  std::string json;  // e.g. "Print the result JSON on stdout (also with --out)"
};

// Adds the common options to `command`, in a group of their own in its --help.
void add_common_options(CLI::App& command, CommonOptions& options, const CommonOptionHelp& help);

// The stream for summaries and progress: std::cerr, or a stream that drops everything with --quiet.
std::ostream& summary_stream(const CommonOptions& options);

}  // namespace sprout::cli
