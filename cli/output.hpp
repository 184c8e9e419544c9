#pragma once
// Writing results: to stdout, or to a file that appears whole or not at all.
#include <nlohmann/json.hpp>

#include <string>

namespace sprout::cli {

// Writes text to `file` through a temporary sibling and a rename, so a crash or an error never
// leaves a partial file. Throws InputError (field --out) when the file cannot be written.
void write_file_atomically(const std::string& file, const std::string& text);

// JSON to stdout when file is empty or "-", else atomically to the file.
void emit_json(const nlohmann::json& document, const std::string& file);

}  // namespace sprout::cli
