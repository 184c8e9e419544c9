#pragma once
// Named, typed, range-checked options that a component declares and a command line sets by string
// (`--set name=value`), in the manner of OMPL's planner parameters.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sprout {

enum class OptionKind { real, integer, boolean };

struct OptionSpec {
  std::string name;
  std::string description;  // one line
  OptionKind kind = OptionKind::real;
  double default_value = 0;
  double min = 0, max = 0;  // inclusive range (ignored for booleans)
};

class OptionValues {
 public:
  OptionValues() = default;
  explicit OptionValues(std::vector<OptionSpec> specs);

  // Sets from text ("0.5", "12", on/off, true/false, yes/no, 1/0 in any case). Throws InputError
  // with field "options.<name>" (the command line says --set <name>) for an unknown name (with the
  // closest known one), a malformed value, a non-integer for an integer option, or a value outside
  // the range.
  void set(const std::string& name, const std::string& text);
  // Parses "name=value" and sets it.
  void assign(const std::string& assignment);

  double real(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool flag(const std::string& name) const;
  bool has(const std::string& name) const;

  const std::vector<OptionSpec>& specs() const { return specs_; }
  // {"name": value, ...} with booleans as true/false and integers as integers.
  nlohmann::json to_json() const;

 private:
  std::size_t index_of(const std::string& name) const;
  std::vector<OptionSpec> specs_;
  std::vector<double> values_;
};

}  // namespace sprout
