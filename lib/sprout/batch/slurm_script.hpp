#pragma once
// The two batch scripts of `sprout batch slurm` (docs/batch.md, "On a cluster"): a job array whose
// every element runs one block of a manifest with `sprout batch run`, and a merge job meant to
// run after it (`--dependency=afterok:<array job>`). Text only: writing and submitting them is the
// command line's. Every path in them is absolute, so that they run from any folder of any node
// that sees the same files.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sprout {

struct SlurmScriptOptions {
  std::filesystem::path sprout;    // the `sprout` program the jobs run; absolute
  std::filesystem::path manifest;  // the manifest; absolute
  std::filesystem::path out;       // the batch folder (`--out DIR` of `sprout batch run`); absolute
  std::size_t tasks = 0;           // lines (tasks) of the manifest, at least 1
  std::size_t chunk = 1;           // at most this many tasks per array element, at least 1
  std::size_t max_running = 0;     // at most this many elements at once (`%K`); 0: no limit
  std::vector<std::string> sbatch_options;  // more sbatch options, written into both scripts
};

// Elements of the array: ceil(tasks / chunk). Element I runs shard I/N of `sprout batch run`,
// the lines [floor(I*tasks/N), floor((I+1)*tasks/N)), never more than `chunk` of them.
std::size_t slurm_array_size(std::size_t tasks, std::size_t chunk);

// DIR/slurm/ and its files: the scripts, and logs/ for the jobs' output.
std::filesystem::path slurm_folder(const std::filesystem::path& out);
std::filesystem::path slurm_array_script_path(const std::filesystem::path& out);
std::filesystem::path slurm_merge_script_path(const std::filesystem::path& out);
std::filesystem::path slurm_log_folder(const std::filesystem::path& out);

// What the merge job writes: DIR/table.csv, DIR/table.json and DIR/ompl.log.
std::filesystem::path slurm_table_path(const std::filesystem::path& out);
std::filesystem::path slurm_json_path(const std::filesystem::path& out);
std::filesystem::path slurm_ompl_log_path(const std::filesystem::path& out);

// The scripts. Throws std::invalid_argument when the options break the rules above (a relative
// path, no tasks, chunk 0) or a pass-through option sprout sets itself (--array, --dependency,
// --output, --error, --wrap) or one with a line break.
std::string slurm_array_script(const SlurmScriptOptions& options);
std::string slurm_merge_script(const SlurmScriptOptions& options);

// `text` as one word for bash: itself when it is made of safe characters only, else in single
// quotes (a quote inside written '\'').
std::string shell_word(std::string_view text);

// The sbatch options sprout writes itself; `option` ("--array=0-3", "-a", "--output", ...) is
// one of them, in long or short form, with or without its value.
bool is_reserved_sbatch_option(std::string_view option);

}  // namespace sprout
