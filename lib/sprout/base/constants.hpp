#pragma once
// Constants that several translation units use, defined once (a unity build puts several .cpp
// files into one, where two file-local copies would clash).
#include <limits>
#include <numbers>

namespace sprout {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

}  // namespace sprout
