#pragma once
// A number given on the command line (a weight, a coordinate): the whole text must be one finite
// decimal number, so that "12abc", "nan" and "inf" are refused rather than cut or passed on.
#include <string>

namespace sprout::cli {

// Throws InputError naming `option`: "'TEXT' is not a finite number".
double parse_finite_number(const std::string& text, const std::string& option);

}  // namespace sprout::cli
