#include "finite_number.hpp"

#include <cmath>
#include <exception>

#include "sprout/base/input_error.hpp"

namespace sprout::cli {

double parse_finite_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;  // std::stod throws for no number at all and for one out of range
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw InputError(option, "'" + text + "' is not a finite number");
  }
  return value;
}

}  // namespace sprout::cli
