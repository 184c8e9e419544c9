#include "sprout/pipeline/named_options.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "sprout/base/input_error.hpp"
#include "sprout/io/json_fields.hpp"

namespace sprout {
namespace {

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

OptionValues::OptionValues(std::vector<OptionSpec> specs) : specs_(std::move(specs)) {
  for (const auto& s : specs_) values_.push_back(s.default_value);
}

std::size_t OptionValues::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    if (specs_[i].name == name) return i;
  }
  std::vector<std::string> names;
  for (const auto& s : specs_) names.push_back(s.name);
  const std::string hint = closest_name(name, names);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("options." + name, "unknown option" +
                                          (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                                          "; options: " + (known.empty() ? "none" : known));
}

bool OptionValues::has(const std::string& name) const {
  for (const auto& s : specs_) {
    if (s.name == name) return true;
  }
  return false;
}

void OptionValues::set(const std::string& name, const std::string& text) {
  const std::size_t i = index_of(name);
  const OptionSpec& spec = specs_[i];
  const std::string field = "options." + name;
  if (spec.kind == OptionKind::boolean) {
    // `sprout list` shows on|off; the other usual spellings mean the same, in any case.
    std::string word = text;
    for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (word == "on" || word == "true" || word == "yes" || word == "1") {
      values_[i] = 1;
    } else if (word == "off" || word == "false" || word == "no" || word == "0") {
      values_[i] = 0;
    } else {
      throw InputError(field,
                       "expected on or off (or true/false, yes/no, 1/0), got '" + text + "'");
    }
    return;
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw InputError(field, "expected a number, got '" + text + "'");
  }
  if (spec.kind == OptionKind::integer && v != std::floor(v)) {
    throw InputError(field, "expected a whole number, got '" + text + "'");
  }
  if (v < spec.min || v > spec.max) {
    throw InputError(field, "must be in [" + format_number(spec.min) + ", " +
                                format_number(spec.max) + "], got " + text);
  }
  values_[i] = v;
}

void OptionValues::assign(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("options", "expected name=value, got '" + assignment + "'");
  }
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

double OptionValues::real(const std::string& name) const {
  return values_[index_of(name)];
}

long long OptionValues::integer(const std::string& name) const {
  return static_cast<long long>(values_[index_of(name)]);
}

bool OptionValues::flag(const std::string& name) const {
  return values_[index_of(name)] != 0;
}

nlohmann::json OptionValues::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    switch (specs_[i].kind) {
      case OptionKind::boolean:
        j[specs_[i].name] = values_[i] != 0;
        break;
      case OptionKind::integer:
        j[specs_[i].name] = static_cast<long long>(values_[i]);
        break;
      case OptionKind::real:
        j[specs_[i].name] = values_[i];
        break;
    }
  }
  return j;
}

}  // namespace sprout
