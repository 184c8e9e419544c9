#pragma once
// The one error type for bad user input: it names the field and the problem, so the command line
// can print a single clear line and exit with code 2.
#include <stdexcept>
#include <string>

namespace sprout {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string problem)
      : std::runtime_error(field.empty() ? problem : field + ": " + problem),
        field_(std::move(field)),
        problem_(std::move(problem)) {}

  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string field_;
  std::string problem_;
};

}  // namespace sprout
