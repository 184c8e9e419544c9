// OptionTable (sprout/pipeline/option_table.hpp): options declared once on a parameter struct.
#include <doctest/doctest.h>

#include <cstddef>
#include <stdexcept>

#include "sprout/base/input_error.hpp"
#include "sprout/pipeline/option_table.hpp"

using namespace sprout;

namespace {

struct Inner {
  double gain = 0.25;
  bool on = true;
};

struct Params {
  double rate = 1.5;
  int steps = 8;
  std::size_t count = 16;
  unsigned narrow = 3;
  bool fast = false;
  Inner inner;
  double undeclared = 7;  // no option sets it
};

OptionTable<Inner> inner_table() {
  OptionTable<Inner> t;
  t.real("gain", &Inner::gain, 0, 1, "a gain").flag("on", &Inner::on, "a switch");
  return t;
}

OptionTable<Params> table(const Params& defaults = {}) {
  OptionTable<Params> t(defaults);
  t.real("rate", &Params::rate, 0, 10, "a rate")
      .integer("steps", &Params::steps, 1, 100, "an int")
      .integer("count", &Params::count, 0, 1000, "a size_t")
      .integer("narrow", &Params::narrow, 1, 9, "an unsigned")
      .flag("fast", &Params::fast, "a flag")
      .include(&Params::inner, inner_table());
  return t;
}

}  // namespace

TEST_CASE("option table: the specs are the declarations, their defaults the struct's fields") {
  const Params d;
  const auto specs = table().specs();
  REQUIRE(specs.size() == 7);
  CHECK(specs[0].name == "rate");
  CHECK(specs[0].description == "a rate");
  CHECK(specs[0].kind == OptionKind::real);
  CHECK(specs[0].default_value == d.rate);
  CHECK(specs[0].min == 0);
  CHECK(specs[0].max == 10);
  CHECK(specs[1].kind == OptionKind::integer);
  CHECK(specs[1].default_value == d.steps);
  CHECK(specs[2].default_value == static_cast<double>(d.count));
  CHECK(specs[3].default_value == d.narrow);
  CHECK(specs[4].kind == OptionKind::boolean);
  CHECK(specs[4].default_value == (d.fast ? 1 : 0));
  CHECK(specs[4].min == 0);
  CHECK(specs[4].max == 1);
  // An included table's options follow, in its order, with the including struct's defaults.
  CHECK(specs[5].name == "gain");
  CHECK(specs[5].default_value == d.inner.gain);
  CHECK(specs[6].name == "on");
  CHECK(specs[6].default_value == (d.inner.on ? 1 : 0));
}

TEST_CASE("option table: the defaults come from the value it was made with (a preset)") {
  Params preset;
  preset.rate = 2.5;
  preset.fast = !preset.fast;
  preset.inner.gain = 0.75;
  const auto t = table(preset);
  const auto specs = t.specs();
  CHECK(specs[0].default_value == preset.rate);
  CHECK(specs[4].default_value == (preset.fast ? 1 : 0));
  CHECK(specs[5].default_value == preset.inner.gain);  // not inner_table()'s own default
  CHECK(t.values_of(t.defaults()) == t.values_of(preset));
}

TEST_CASE("option table: applying the defaults gives the defaults back") {
  const Params preset{4, 12, 99, 5, true, {0.5, false}, 3};
  const auto t = table(preset);
  const Params p = t.apply(OptionValues(t.specs()));
  CHECK(t.values_of(p) == t.values_of(preset));
  CHECK(p.undeclared == preset.undeclared);
}

TEST_CASE("option table: each option sets its own field and no other") {
  const auto t = table();
  const Params d;
  const std::vector<double> before = t.values_of(d);
  struct Case {
    const char* assignment;
    std::size_t index;  // in specs()
    double value;
  };
  const Case cases[] = {{"rate=3.25", 0, 3.25}, {"steps=42", 1, 42}, {"count=640", 2, 640},
                        {"narrow=9", 3, 9},     {"fast=on", 4, 1},   {"gain=0.125", 5, 0.125},
                        {"on=off", 6, 0}};
  for (const Case& c : cases) {
    CAPTURE(c.assignment);
    OptionValues values(t.specs());
    values.assign(c.assignment);
    const Params p = t.apply(values);
    std::vector<double> expected = before;
    expected[c.index] = c.value;
    CHECK(t.values_of(p) == expected);
    CHECK(p.undeclared == d.undeclared);
  }
  OptionValues values(t.specs());
  values.assign("steps=5");
  CHECK_THROWS_AS(values.assign("count=123456"), InputError);  // out of range: nothing set
  const Params p = t.apply(values);
  CHECK(p.steps == 5);
  CHECK(p.count == d.count);
}

TEST_CASE("option table: --set is range-checked by the declared ranges") {
  OptionValues values(table().specs());
  CHECK_THROWS_WITH_AS(values.assign("rate=10.5"), doctest::Contains("must be in [0, 10]"),
                       InputError);
  CHECK_THROWS_WITH_AS(values.assign("steps=0"), doctest::Contains("must be in [1, 100]"),
                       InputError);
  CHECK_THROWS_WITH_AS(values.assign("steps=2.5"), doctest::Contains("whole number"), InputError);
  CHECK_THROWS_WITH_AS(values.assign("gain=2"), doctest::Contains("must be in [0, 1]"), InputError);
  CHECK_THROWS_WITH_AS(values.assign("fast=maybe"), doctest::Contains("on or off"), InputError);
}

TEST_CASE("option table: a boolean takes on/off, true/false, yes/no and 1/0 in any case") {
  OptionValues values(table().specs());
  for (const char* yes : {"on", "true", "yes", "1", "ON", "Yes", "TRUE"}) {
    CAPTURE(yes);
    values.assign(std::string("fast=") + yes);
    CHECK(values.flag("fast"));
  }
  for (const char* no : {"off", "false", "no", "0", "OFF", "No"}) {
    CAPTURE(no);
    values.assign(std::string("fast=") + no);
    CHECK_FALSE(values.flag("fast"));
  }
}

TEST_CASE("option table: a declaration that could never be set is refused when it is made") {
  OptionTable<Params> t;
  CHECK_THROWS_WITH_AS(t.real("rate", &Params::rate, 2, 10, "default below"),
                       doctest::Contains("default is outside its range"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(t.integer("steps", &Params::steps, 1, 7, "default above"),
                       doctest::Contains("default is outside its range"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(t.real("rate", &Params::rate, 10, 0, "empty"),
                       doctest::Contains("range is empty"), std::invalid_argument);
  CHECK_THROWS_AS(t.real("", &Params::rate, 0, 10, "no name"), std::invalid_argument);
  t.real("rate", &Params::rate, 0, 10, "a rate");
  CHECK_THROWS_WITH_AS(t.real("rate", &Params::undeclared, 0, 10, "again"),
                       doctest::Contains("declared twice"), std::invalid_argument);
  // An included default is checked against the including struct's value.
  Params preset;
  preset.inner.gain = 3;
  OptionTable<Params> with_preset(preset);
  CHECK_THROWS_AS(with_preset.include(&Params::inner, inner_table()), std::invalid_argument);
}

TEST_CASE("option table: values of another table's options are left alone") {
  // A pagmo seeder's values hold its population options and its algorithm's: each table reads
  // its own.
  std::vector<OptionSpec> specs = table().specs();
  specs.push_back({"other", "someone else's", OptionKind::real, 1, 0, 2});
  OptionValues values(specs);
  values.assign("other=2");
  values.assign("rate=0.5");
  CHECK(table().apply(values).rate == 0.5);
  CHECK_THROWS_AS(table().apply(OptionValues(inner_table().specs())), InputError);
}
