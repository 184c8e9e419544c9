#pragma once
// The tolerance of an exact Z against a value worked by hand: the cost-model spec promises
// agreement to 1e-9 relative. doctest's default Approx (about 1e-5) would pass a wrong constant in
// the sixth digit.
#include <doctest/doctest.h>

namespace sprout::test {

constexpr double kSpecRelativeTolerance = 1e-9;

inline doctest::Approx spec_exact(double value) {
  return doctest::Approx(value).epsilon(kSpecRelativeTolerance);
}

}  // namespace sprout::test
