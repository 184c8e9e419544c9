// Every built-in seeder's and refiner's options are declared once, on the struct it is built
// from: what the registry lists is that struct's defaults, `create` with no --set builds that
// struct, and a seeder built from the struct directly seeds as the registry's defaults do (so a
// default such as mspgpp's choice_pool cannot differ between the two again).
#include <doctest/doctest.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gwo/gwo_seeder.hpp"
#include "ipopt/ipopt_refiner.hpp"
#include "nlopt/nlopt_refiner.hpp"
#include "plant_growth/plant_growth_options.hpp"
#include "pso/pso_seeder.hpp"
#include "rrt/rrt_seeder.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

// What a table declares and what it gives back, as numbers in the order of its specs.
struct Declared {
  std::vector<OptionSpec> specs;
  std::vector<double> struct_defaults;  // the fields of the struct as its type defaults them
  std::vector<double> created;          // the fields of what apply() makes of the given values
};

template <class P>
Declared declared(const OptionTable<P>& table, const P& struct_default,
                  const OptionValues& registered) {
  return {table.specs(), table.values_of(struct_default), table.values_of(table.apply(registered))};
}

using Check = std::function<Declared(const OptionValues&)>;

plant_growth::PlantGrowthConfig with_default_growth(plant_growth::PlantGrowthConfig preset) {
  return {plant_growth::GrowthParams{}, preset.strategies};
}

std::map<std::string, Check> seeder_tables() {
  using namespace plant_growth;
  std::map<std::string, Check> t;
  t["mspgpp"] = [](const OptionValues& o) {
    return declared(plant_growth_options(mspgpp_preset()), with_default_growth(mspgpp_preset()), o);
  };
  t["pgpp"] = [](const OptionValues& o) {
    return declared(plant_growth_options(pgpp_preset()), PlantGrowthConfig{}, o);
  };
  t["pso"] = [](const OptionValues& o) {
    return declared(pso::pso_options(), pso::PsoParams{}, o);
  };
  t["gwo"] = [](const OptionValues& o) {
    return declared(gwo::gwo_options(), gwo::GwoParams{}, o);
  };
  t["rrt"] = [](const OptionValues& o) {
    return declared(rrt::rrt_options(), rrt::RrtSeederParams{}, o);
  };
  return t;
}

std::map<std::string, Check> refiner_tables() {
  std::map<std::string, Check> t;
  for (const std::string& a : nlopt_algorithm_names()) {
    t["nlopt:" + a] = [a](const OptionValues& o) {
      return declared(nlopt_options(a), NloptRefinerOptions{}, o);
    };
  }
  t["ipopt"] = [](const OptionValues& o) {
    return declared(ipopt::ipopt_options(), ipopt::IpoptRefinerOptions{}, o);
  };
  return t;
}

template <class Registry>
void check_registry(const Registry& registry, const std::map<std::string, Check>& tables) {
  for (const std::string& name : registry.names()) {
    CAPTURE(name);
    const auto table = tables.find(name);
    REQUIRE_MESSAGE(table != tables.end(), "a registered component this test does not know");
    const OptionValues registered = registry.default_options(name);
    const Declared d = table->second(registered);
    const std::vector<OptionSpec>& listed = registry.info(name).options;
    REQUIRE(listed.size() == d.specs.size());
    for (std::size_t i = 0; i < listed.size(); ++i) {
      CAPTURE(listed[i].name);
      CHECK(listed[i].name == d.specs[i].name);
      CHECK(listed[i].description == d.specs[i].description);
      CHECK(listed[i].kind == d.specs[i].kind);
      CHECK(listed[i].min == d.specs[i].min);
      CHECK(listed[i].max == d.specs[i].max);
      // What `sprout list` shows is the struct's default ...
      CHECK(listed[i].default_value == d.struct_defaults[i]);
      // ... and what `create` with no --set builds.
      CHECK(d.created[i] == d.struct_defaults[i]);
    }
    CHECK_NOTHROW(registry.create(name, registered));
  }
}

void check_same_seeding(const SeedResult& a, const SeedResult& b) {
  CHECK(a.history == b.history);
  CHECK(a.evaluations == b.evaluations);
  REQUIRE(a.candidates.size() == b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    CHECK(a.candidates[i].evaluation.total == b.candidates[i].evaluation.total);
    CHECK(a.candidates[i].control_points == b.candidates[i].control_points);
  }
}

}  // namespace

TEST_CASE("registered options: every seeder's defaults are its struct's, and create builds it") {
  check_registry(builtin_seeder_registry(), seeder_tables());
}

TEST_CASE("registered options: every refiner's defaults are its struct's, and create builds it") {
  check_registry(builtin_refiner_registry(), refiner_tables());
}

TEST_CASE("registered options: a seeder built from its struct seeds as the registry's defaults") {
  using namespace plant_growth;
  const SeederRegistry registry = builtin_seeder_registry();
  const Problem problem = test::paper_problem();
  const SeedRequest request{3, Budget{4, 0, 0}, 3};
  const auto by_registry = [&](const std::string& name) {
    return registry.create(name, registry.default_options(name))->seed(problem, request);
  };
  SUBCASE("mspgpp") {
    const PlantGrowthSeeder direct(GrowthParams{}, mspgpp_preset().strategies);
    check_same_seeding(direct.seed(problem, request), by_registry("mspgpp"));
  }
  SUBCASE("pgpp") {
    const PlantGrowthSeeder direct(GrowthParams{}, Strategies{});
    check_same_seeding(direct.seed(problem, request), by_registry("pgpp"));
  }
  SUBCASE("pso") {
    check_same_seeding(pso::PsoSeeder(pso::PsoParams{}).seed(problem, request), by_registry("pso"));
  }
  SUBCASE("gwo") {
    check_same_seeding(gwo::GwoSeeder(gwo::GwoParams{}).seed(problem, request), by_registry("gwo"));
  }
  SUBCASE("rrt") {
    check_same_seeding(rrt::RrtSeeder().seed(problem, request), by_registry("rrt"));
  }
}
