#pragma once
// The one error type for bad user input: it names the field and the problem, so the command line
// can print a single clear line and exit with code 2.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sprout {

// `text` with every control character written as an escape (\n, \t, \x01 ...). Field names and
// problems quote the user's input (keys, strings, GDAL's messages); escaping keeps the error one
// line whatever they hold.
inline std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string problem)
      : std::runtime_error(one_line(field.empty() ? problem : field + ": " + problem)),
        field_(std::move(field)),
        problem_(std::move(problem)) {}

  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string field_;
  std::string problem_;
};

}  // namespace sprout
