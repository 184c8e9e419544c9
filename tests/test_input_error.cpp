// InputError: the message is "field: problem" on one line, whatever bytes the input held.
#include <doctest/doctest.h>

#include <string>

#include "sprout/base/input_error.hpp"

TEST_CASE("input error: the message names the field, then the problem") {
  const sprout::InputError e("uav.speed", "must be positive, got -1");
  CHECK(std::string(e.what()) == "uav.speed: must be positive, got -1");
  CHECK(e.field() == "uav.speed");
  CHECK(e.problem() == "must be positive, got -1");
  CHECK(std::string(sprout::InputError("", "no field").what()) == "no field");
}

TEST_CASE("input error: control characters and bytes that are not UTF-8 are escaped") {
  CHECK(sprout::one_line("a\nb\rc\td") == "a\\nb\\rc\\td");
  CHECK(sprout::one_line(std::string("nul\0bell\x07 del\x7f", 14)) == "nul\\x00bell\\x07 del\\x7f");
  CHECK(sprout::one_line("\xff\xfe") == "\\xff\\xfe");
  CHECK(sprout::one_line("cut \xc3") == "cut \\xc3");  // a sequence cut short
  CHECK(sprout::one_line("overlong \xc0\xaf") == "overlong \\xc0\\xaf");
  CHECK(sprout::one_line("surrogate \xed\xa0\x80") == "surrogate \\xed\\xa0\\x80");
  // Valid UTF-8 passes unchanged: names and files may be in any script.
  CHECK(sprout::one_line("Z\xc3\xbcrich \xe2\x82\xac \xf0\x9f\x8c\xb1") ==
        "Z\xc3\xbcrich \xe2\x82\xac \xf0\x9f\x8c\xb1");
  const sprout::InputError e("a\nb", "unknown field");
  CHECK(std::string(e.what()) == "a\\nb: unknown field");
  CHECK(e.field() == "a\nb");  // the field itself is kept as the input spelt it
}
