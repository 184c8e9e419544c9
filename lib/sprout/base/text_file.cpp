#include "sprout/base/text_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

// Messages are built in a stream: g++ 12 warns falsely (-Wrestrict) on chains of std::string +.
template <typename... Parts>
[[noreturn]] void fail(const std::string& field, const Parts&... parts) {
  std::ostringstream problem;
  (problem << ... << parts);
  throw InputError(field, problem.str());
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file, std::size_t max_bytes,
                           const std::string& field, const std::string& limit_name) {
  const std::string& name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) fail(field, "'", name, "' does not exist");
  if (std::filesystem::is_directory(status)) fail(field, "'", name, "' is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(field, "cannot open file '", name, "'");
  // Read in chunks up to one byte past the limit rather than trusting the file's size: a pipe or
  // a device has none.
  std::string text;
  std::vector<char> chunk(1 << 16);
  while (in && text.size() <= max_bytes) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > max_bytes) {
    fail(field, "'", name, "' is larger than ", max_bytes / (1024 * 1024), " MB (", limit_name,
         ")");
  }
  if (in.bad()) fail(field, "cannot read file '", name, "'");
  return text;
}

}  // namespace sprout
