#include "sprout/batch/slurm_script.hpp"

#include <array>
#include <stdexcept>

namespace sprout {
namespace {

namespace fs = std::filesystem;

// s += each part (GCC 12 warns, wrongly, on chains of "literal" + std::string).
template <typename... Parts>
void append(std::string& s, const Parts&... parts) {
  (s.append(parts), ...);
}

void require_absolute(const fs::path& path, const char* what) {
  if (!path.is_absolute()) {
    throw std::invalid_argument(std::string("slurm script: the ") + what + " path '" +
                                path.string() + "' is not absolute");
  }
}

void check(const SlurmScriptOptions& o) {
  require_absolute(o.sprout, "sprout");
  require_absolute(o.manifest, "manifest");
  require_absolute(o.out, "output folder");
  if (o.tasks == 0) throw std::invalid_argument("slurm script: the manifest has no tasks");
  if (o.chunk == 0) throw std::invalid_argument("slurm script: the chunk must be at least 1");
  for (const auto& option : o.sbatch_options) {
    if (is_reserved_sbatch_option(option)) {
      throw std::invalid_argument("slurm script: sprout sets '" + option + "' itself");
    }
  }
}

// One word of a `#SBATCH` line: sbatch splits the line at blanks and takes double quotes around
// a word or a part of it, but has no escape for a double quote or a line break.
std::string sbatch_word(const std::string& text) {
  if (text.find_first_of("\"\n\r") != std::string::npos) {
    throw std::invalid_argument("slurm script: '" + text +
                                "' has a double quote or a line break, which a #SBATCH line "
                                "cannot hold");
  }
  if (!text.empty() && text.find_first_of(" \t'#") == std::string::npos) return text;
  std::string word = "\"";
  word += text;
  word += '"';
  return word;
}

// A file name pattern of sbatch (--output): '%' introduces a field, so the folder's own '%' is
// written "%%".
std::string sbatch_file_pattern(const fs::path& folder, const std::string& name) {
  std::string escaped;
  for (char c : folder.string()) {
    if (c == '%') escaped += '%';
    escaped += c;
  }
  append(escaped, "/", name);
  return escaped;
}

std::string sbatch_lines(const SlurmScriptOptions& o) {
  if (o.sbatch_options.empty()) return {};
  std::string line = "#SBATCH";
  for (const auto& option : o.sbatch_options) {
    line += ' ';
    line += sbatch_word(option);
  }
  line += '\n';
  return line;
}

}  // namespace

std::size_t slurm_array_size(std::size_t tasks, std::size_t chunk) {
  if (chunk == 0) throw std::invalid_argument("slurm script: the chunk must be at least 1");
  return tasks / chunk + (tasks % chunk != 0 ? 1 : 0);
}

fs::path slurm_folder(const fs::path& out) {
  return out / "slurm";
}
fs::path slurm_array_script_path(const fs::path& out) {
  return slurm_folder(out) / "array.sbatch";
}
fs::path slurm_merge_script_path(const fs::path& out) {
  return slurm_folder(out) / "merge.sbatch";
}
fs::path slurm_log_folder(const fs::path& out) {
  return slurm_folder(out) / "logs";
}
fs::path slurm_table_path(const fs::path& out) {
  return out / "table.csv";
}
fs::path slurm_json_path(const fs::path& out) {
  return out / "table.json";
}
fs::path slurm_ompl_log_path(const fs::path& out) {
  return out / "ompl.log";
}

std::string shell_word(std::string_view text) {
  static constexpr std::string_view kSafe =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%";
  if (!text.empty() && text.find_first_not_of(kSafe) == std::string_view::npos) {
    return std::string(text);
  }
  std::string word = "'";
  for (char c : text) {
    if (c == '\'') {
      word += "'\\''";
    } else {
      word += c;
    }
  }
  return word + "'";
}

bool is_reserved_sbatch_option(std::string_view option) {
  static constexpr std::array<std::string_view, 5> kLong = {"--array", "--dependency", "--output",
                                                            "--wrap", "--parsable"};
  static constexpr std::array<std::string_view, 3> kShort = {"-a", "-d", "-o"};
  for (const auto name : kLong) {
    if (option == name || (option.size() > name.size() && option.substr(0, name.size()) == name &&
                           option[name.size()] == '=')) {
      return true;
    }
  }
  for (const auto name : kShort) {
    if (option.substr(0, 2) == name) return true;  // "-a", or "-a0-3" with its value attached
  }
  return false;
}

std::string slurm_array_script(const SlurmScriptOptions& o) {
  check(o);
  const std::string n = std::to_string(slurm_array_size(o.tasks, o.chunk));
  std::string array = "0-";
  array += std::to_string(slurm_array_size(o.tasks, o.chunk) - 1);
  if (o.max_running > 0) append(array, "%", std::to_string(o.max_running));

  std::string s = "#!/bin/bash\n";
  append(s, "# Written by `sprout batch slurm`: ", std::to_string(o.tasks),
         " tasks of the manifest in ", n, " array elements of at most ", std::to_string(o.chunk),
         ".\n");
  append(s, "# Element I runs shard I/", n,
         ": `sprout batch run` takes I and N from SLURM_ARRAY_TASK_ID,\n"
         "# SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT, and skips every task whose result is\n"
         "# already in the folder: submit the script again to run what is missing. merge.sbatch\n"
         "# merges, submitted with --dependency=afterok:<this job's id>.\n");
  append(s, "#SBATCH --job-name=sprout-batch\n");
  append(s, "#SBATCH --array=", array, "\n");
  append(s, "#SBATCH --output=",
         sbatch_word(sbatch_file_pattern(slurm_log_folder(o.out), "array-%A_%a.out")), "\n");
  append(s, sbatch_lines(o));
  append(s, "# Tasks at once within the element: one per CPU it was given (--cpus-per-task).\n");
  append(s, "exec ", shell_word(o.sprout.string()), " batch run ", shell_word(o.manifest.string()),
         " --out ", shell_word(o.out.string()), " --jobs \"${SLURM_CPUS_PER_TASK:-1}\"\n");
  return s;
}

std::string slurm_merge_script(const SlurmScriptOptions& o) {
  check(o);
  std::string s = "#!/bin/bash\n";
  append(s,
         "# Written by `sprout batch slurm`: merges the results in the folder once the array job "
         "is\n# done; submitted with --dependency=afterok:<the array job's id>, it runs only when "
         "every\n# element succeeded.\n");
  append(s, "#SBATCH --job-name=sprout-merge\n");
  append(s, "#SBATCH --output=",
         sbatch_word(sbatch_file_pattern(slurm_log_folder(o.out), "merge-%j.out")), "\n");
  append(s, sbatch_lines(o));
  append(s, "exec ", shell_word(o.sprout.string()), " batch merge ", shell_word(o.out.string()),
         " --out ", shell_word(slurm_table_path(o.out).string()), " --json ",
         shell_word(slurm_json_path(o.out).string()), " --ompl-log ",
         shell_word(slurm_ompl_log_path(o.out).string()), "\n");
  return s;
}

}  // namespace sprout
