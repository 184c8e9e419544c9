#pragma once
// Options declared once, in the manner of OMPL's declareParam: each option's name, range, help
// and the field of the component's parameter struct it sets are written in one place, and its
// default is read from a value of that struct (its own defaults, or a preset such as mspgpp's).
// A table gives the OptionSpecs a registry entry lists (what `sprout list` shows and `--set`
// checks) and turns the OptionValues its `create` receives back into the struct:
//
//   const auto table = OptionTable<PsoParams>()
//                          .integer("swarm", &PsoParams::swarm, 2, 100000, "particles")
//                          .real("c1", &PsoParams::c1, 0, 4, "individual learning factor");
//   SeederInfo{"pso", ..., table.specs(), [table](const OptionValues& o) {
//     return std::make_unique<PsoSeeder>(table.apply(o)); }};
//
// So no component reads an option back by its name, and a default cannot disagree with the
// struct's: whoever builds the component from the struct gets what the registry's defaults give.
#include <concepts>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sprout/pipeline/named_options.hpp"

namespace sprout {

template <class Params>
class OptionTable {
 public:
  // defaults: the value every option's default is read from, and that apply() starts from (so a
  // field no option sets keeps it).
  explicit OptionTable(Params defaults = Params{}) : defaults_(std::move(defaults)) {}

  // A real option in [min, max] setting `field`.
  OptionTable& real(std::string name, double Params::*field, double min, double max,
                    std::string help) {
    add({{std::move(name), std::move(help), OptionKind::real, 0, min, max},
         [field](const Params& p) { return p.*field; },
         [field](Params& p, double v) { p.*field = v; }});
    return *this;
  }

  // A whole-number option in [min, max] setting an integer field of any width.
  template <std::integral Int>
  requires(!std::same_as<Int, bool>) OptionTable& integer(std::string name, Int Params::*field,
                                                          double min, double max,
                                                          std::string help) {
    add({{std::move(name), std::move(help), OptionKind::integer, 0, min, max},
         [field](const Params& p) { return static_cast<double>(p.*field); },
         [field](Params& p, double v) { p.*field = static_cast<Int>(static_cast<long long>(v)); }});
    return *this;
  }

  // An on/off option setting `field`.
  OptionTable& flag(std::string name, bool Params::*field, std::string help) {
    add({{std::move(name), std::move(help), OptionKind::boolean, 0, 0, 1},
         [field](const Params& p) { return p.*field ? 1.0 : 0.0; },
         [field](Params& p, double v) { p.*field = v != 0; }});
    return *this;
  }

  // The options of a member struct, as `table` declares them, in its order. Their defaults are
  // read from this table's defaults (their `part`), not from `table`'s own.
  template <class Part>
  OptionTable& include(Part Params::*part, const OptionTable<Part>& table) {
    for (const auto& e : table.entries_) {
      add({e.spec, [part, read = e.read](const Params& p) { return read(p.*part); },
           [part, write = e.write](Params& p, double v) { write(p.*part, v); }});
    }
    return *this;
  }

  const Params& defaults() const { return defaults_; }

  // In declaration order, each with its default from defaults().
  std::vector<OptionSpec> specs() const {
    std::vector<OptionSpec> specs;
    for (const auto& e : entries_) {
      specs.push_back(e.spec);
      specs.back().default_value = e.read(defaults_);
    }
    return specs;
  }

  // defaults() with every declared field set from `values` (made from specs(), perhaps with
  // others' options beside them, which are left alone). Throws InputError, as OptionValues does,
  // when an option is missing from them.
  Params apply(const OptionValues& values) const {
    Params p = defaults_;
    for (const auto& e : entries_) e.write(p, value_of(values, e.spec));
    return p;
  }

  // The declared fields of p as numbers, in the order of specs() (booleans 0 or 1).
  std::vector<double> values_of(const Params& p) const {
    std::vector<double> v;
    for (const auto& e : entries_) v.push_back(e.read(p));
    return v;
  }

 private:
  template <class>
  friend class OptionTable;

  struct Entry {
    OptionSpec spec;  // default_value is read from the defaults when the specs are asked for
    std::function<double(const Params&)> read;
    std::function<void(Params&, double)> write;
  };

  static double value_of(const OptionValues& values, const OptionSpec& spec) {
    switch (spec.kind) {
      case OptionKind::boolean:
        return values.flag(spec.name) ? 1.0 : 0.0;
      case OptionKind::integer:
        return static_cast<double>(values.integer(spec.name));
      case OptionKind::real:
        break;
    }
    return values.real(spec.name);
  }

  // A declaration that could never be set as declared is the component's bug, found when its
  // table is built (at registration), not by a user's --set.
  void add(Entry e) {
    const OptionSpec& s = e.spec;
    const auto refuse = [&s](const std::string& why) {
      throw std::invalid_argument("option '" + s.name + "': " + why);
    };
    if (s.name.empty()) refuse("an option needs a name");
    for (const auto& other : entries_) {
      if (other.spec.name == s.name) refuse("declared twice");
    }
    const double d = e.read(defaults_);
    if (s.kind != OptionKind::boolean) {
      if (!(s.min <= s.max)) refuse("its range is empty");
      if (!(d >= s.min && d <= s.max)) refuse("its default is outside its range");
    }
    entries_.push_back(std::move(e));
  }

  Params defaults_;
  std::vector<Entry> entries_;
};

}  // namespace sprout
