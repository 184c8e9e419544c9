#pragma once
// Reading a user's input file (a scenario, a path) whole, with a size limit, so that a wrong file
// (a DEM given as a scenario, a multi-gigabyte log) is refused before it is read into memory.
#include <cstddef>
#include <filesystem>
#include <string>

namespace sprout {

// The bytes of `file`. Throws InputError(field, ...) naming the file when it does not exist, is a
// directory, cannot be opened, or holds more than max_bytes (the message names the limit as
// `limit_name`, e.g. "the limit of scenario files").
std::string read_text_file(const std::filesystem::path& file, std::size_t max_bytes,
                           const std::string& field, const std::string& limit_name);

}  // namespace sprout
