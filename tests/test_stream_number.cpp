// append_number (objective/stream_number.hpp) writes a number exactly as a default std::ostream
// does, so that the violation messages built with it read as they did when built with streams.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/objective/stream_number.hpp"

using namespace sprout;

namespace {

template <class T>
std::string streamed(T x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

template <class T>
std::string appended(T x) {
  std::string out = "prefix ";  // appended to, not replaced
  append_number(out, x);
  return out.substr(7);
}

// A double of random bits: every sign, exponent and mantissa, NaNs and infinities among them.
double random_bits(Rng& rng) {
  const std::uint64_t bits = rng.next();
  double x = 0;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

}  // namespace

TEST_CASE("stream number: doubles read as a default ostream writes them") {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values{0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             0.1,
                             1e-5,
                             1e-4,
                             123456.0,
                             1234567.0,
                             999999.5,
                             9999995.0,
                             0.000123456789,
                             2.5,
                             -299.99999999,
                             inf,
                             -inf,
                             std::numeric_limits<double>::quiet_NaN(),
                             -std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::denorm_min()};
  Rng rng(16);
  for (int i = 0; i < 20000; ++i) values.push_back(random_bits(rng));
  // Coordinates and depths as the messages quote them: metres, to many decimals.
  for (int i = 0; i < 20000; ++i) values.push_back(rng.uniform(-1e4, 1e4));
  for (int i = 0; i < 2000; ++i) values.push_back(std::round(rng.uniform(0, 1e7)) / 8);
  for (const double x : values) {
    CAPTURE(x);
    CHECK(appended(x) == streamed(x));
  }
}

TEST_CASE("stream number: counts and indices read as a default ostream writes them") {
  std::vector<std::size_t> values{0,  1,   9,         10,
                                  99, 100, 123456789, std::numeric_limits<std::size_t>::max()};
  Rng rng(17);
  for (int i = 0; i < 2000; ++i) values.push_back(rng.next() >> rng.index(64));
  for (const std::size_t n : values) {
    CAPTURE(n);
    CHECK(appended(n) == streamed(n));
  }
}
