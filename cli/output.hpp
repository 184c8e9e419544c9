#pragma once
// Writing results: to stdout, or to files that appear whole or not at all.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sprout::cli {

// One file a command writes, and the option that named it (for error messages).
struct OutputFile {
  std::string option;  // e.g. "--out", "--svg"
  std::string path;
  std::string text;
};

// Throws InputError naming the option when a file's folder does not exist, or two options name
// the same file, or stdout ("-") twice. Commands call this before they start work, so bad paths
// cost nothing.
void check_output_paths(const std::vector<OutputFile>& files);

// Writes every file through a temporary sibling, and renames them into place only once all of
// them are written, so that an error never leaves a partial file or a partial set; a file named
// "-" goes to stdout, after the others. Throws InputError naming the option when a file cannot
// be written.
void write_files_atomically(const std::vector<OutputFile>& files);

// One file, the same way.
void write_file_atomically(const std::string& file, const std::string& text,
                           const std::string& option = "--out");

// JSON to stdout when file is empty or "-", else atomically to the file.
void emit_json(const nlohmann::json& document, const std::string& file);

}  // namespace sprout::cli
