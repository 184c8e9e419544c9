#pragma once
// A number's text exactly as a default std::ostream prints it in the classic locale (printf's %g,
// 6 significant digits; an integer in decimal), without building a stream. The violation
// messages of assess_safety quote a few numbers each, and a line through thousands of threats
// collides with hundreds: the streams' locale and facet lookups, not the digits, were a sixth of
// such an evaluation.
#include <charconv>
#include <cstddef>
#include <string>
#include <system_error>

namespace sprout {

// Appends x as `std::ostream << x` writes it with default flags (precision 6, %g).
inline void append_number(std::string& out, double x) {
  char text[64];  // %.6g needs at most 13 characters ("-1.23457e-308")
  const std::to_chars_result r =
      std::to_chars(text, text + sizeof text, x, std::chars_format::general, 6);
  out.append(text, r.ec == std::errc() ? r.ptr : text);
}

// Appends n in decimal, as `std::ostream << n` writes it.
inline void append_number(std::string& out, std::size_t n) {
  char text[24];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, n);
  out.append(text, r.ec == std::errc() ? r.ptr : text);
}

}  // namespace sprout
