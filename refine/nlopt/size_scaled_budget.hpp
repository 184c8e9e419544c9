#pragma once
// SLSQP's objective-call budget for a candidate of n variables. Each SLSQP iteration solves a dense
// least-squares QP over all n variables and the constraint rows (which grow with the segments,
// so with n): its cost grows about as n^3. Measured, a call took about 60 us for a 12-point
// candidate (30 variables) on `paper` and 25-60 ms for a 96-point one (282 variables) on the 20 km
// scaling map with 10 000 threats: the 2000 calls that take the first a tenth of a second took
// the second about a minute. The budget is therefore one of work: up to `reference` variables a
// candidate gets the whole cap; above it, cap * (reference / n)^3 calls, which cost about what the
// cap costs at `reference` variables (docs/refinement.md, *SLSQP's budget and the candidate's
// size*).
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sprout::nlopt_detail {

// The fewest calls a scaled budget leaves: a few SQP steps still lower a long path's Z a lot
// (the 96-point candidate above: from 85 351 to 34 871 in 10 calls).
inline constexpr std::size_t kFewestScaledCalls = 20;

// `cap` calls (0: no limit) for `variables` variables; `reference` 0 turns the scaling off. The
// result is never above `cap` and, once scaled, never below kFewestScaledCalls (nor above cap).
inline std::size_t size_scaled_calls(std::size_t cap, std::size_t variables,
                                     std::size_t reference) {
  if (cap == 0 || reference == 0 || variables <= reference) return cap;
  const double ratio = static_cast<double>(reference) / static_cast<double>(variables);
  const auto scaled =
      static_cast<std::size_t>(std::floor(static_cast<double>(cap) * ratio * ratio * ratio));
  return std::min(cap, std::max(scaled, kFewestScaledCalls));
}

}  // namespace sprout::nlopt_detail
