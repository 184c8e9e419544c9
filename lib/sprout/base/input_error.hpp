#pragma once
// The one error type for bad user input: it names the field and the problem, so the command line
// can print a single clear line and exit with code 2.
#include <stdexcept>
#include <string>
#include <utility>

namespace sprout {

// `text` fit for one line of a terminal: control characters written as escapes (\n, \t, \x01)
// and bytes that are not UTF-8 as \xff. Field names and problems quote the user's input (keys,
// strings, file names, GDAL's messages); escaping keeps every error one readable line.
std::string one_line(const std::string& text);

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
