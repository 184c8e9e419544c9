#include "whole_numbers.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>
#include <set>
#include <string>

namespace sprout::cli {
namespace {

// Returns the problem with `text`, or "" after stripping leading zeros (so that CLI11's
// strtoull, base 0, reads "010" as ten, not as octal eight).
std::string whole_number_problem(std::string& text) {
  const bool digits_only = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
  if (!digits_only) return "must be a whole number 0 or more, got '" + text + "'";
  text.erase(0, std::min(text.find_first_not_of('0'), text.size() - 1));
  const std::string largest = std::to_string(std::numeric_limits<std::uint64_t>::max());
  if (text.size() > largest.size() || (text.size() == largest.size() && text > largest)) {
    return "must be at most " + largest + ", got " + text;
  }
  return "";
}

void add_check(CLI::App& app, std::set<const CLI::Option*>& done) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name() != "UINT" || !done.insert(option).second) continue;
    option->transform(CLI::Validator(whole_number_problem, ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_check(*sub, done);
}

}  // namespace

void check_whole_numbers(CLI::App& app) {
  std::set<const CLI::Option*> done;
  add_check(app, done);
}

}  // namespace sprout::cli
