// Plugins loaded by the library (PluginSet): the example plugin's term and seeder reach the
// objective and the registry; every fault is refused with a message naming --plugin and why.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "input_error_checks.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/base/version.hpp"
#include "sprout/extension/plugin_set.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "test_support.hpp"

using namespace sprout;

namespace {

std::filesystem::path faulty_plugin(const std::string& fault) {
  return std::filesystem::path(SPROUT_TEST_PLUGIN_DIR) / ("libsprout_test_plugin_" + fault + ".so");
}

// The InputError load() throws, which must name --plugin and contain every word.
void check_refused(const std::filesystem::path& file, const std::vector<std::string>& words) {
  PluginSet plugins;
  // The library's word; the command line says --plugin. The message names the file.
  std::vector<std::string> expected = words;
  expected.insert(expected.begin(), file.string());
  test::check_input_error([&] { plugins.load(file); }, "plugin", expected);
  CHECK(plugins.empty());
}

}  // namespace

TEST_CASE("plugins: the example plugin adds its cost term and seeder") {
  PluginSet plugins;
  plugins.load(SPROUT_EXAMPLE_PLUGIN);
  plugins.load(SPROUT_EXAMPLE_PLUGIN);  // the same file again: loaded once
  REQUIRE(plugins.plugins().size() == 1);
  CHECK(plugins.plugins()[0].name == "example");
  CHECK(plugins.plugins()[0].terms == std::vector<std::string>{"climb_energy"});
  CHECK(plugins.plugins()[0].seeders == std::vector<std::string>{"detour"});

  auto scenario = std::make_shared<const Scenario>(resolve_scenario("paper"));
  auto objective = std::make_shared<Objective>(scenario);
  plugins.add_terms_to(*objective);
  CHECK(objective->terms().size() == 5);
  CHECK(objective->weight("climb_energy") == 10.0);
  // The straight line climbs nowhere (300 m to 250 m): the term is 0 on it, and positive on the
  // reverse direction's climb.
  const Evaluation e = objective->evaluate({scenario->start, scenario->target});
  CHECK(e.term("climb_energy") == 0.0);
  CHECK(objective->terms().back().term->value(*scenario, {scenario->target, scenario->start}) ==
        doctest::Approx(2.0 * 9.81 * 50 / 1000));

  SeederRegistry registry = builtin_seeder_registry();
  plugins.add_seeders_to(registry);
  const Problem problem{objective, SplineSpec{}};
  const SeedResult r = registry.create("detour", registry.default_options("detour"))
                           ->seed(problem, SeedRequest{5, Budget{60, 0, 0}, 2});
  CHECK(r.iterations == 60);
  REQUIRE(r.found());
  CHECK(r.candidates.front().evaluation.feasible);
  // The same seed, the same result: the plugin's seeder draws from sprout::Rng.
  const SeedResult again = registry.create("detour", registry.default_options("detour"))
                               ->seed(problem, SeedRequest{5, Budget{60, 0, 0}, 2});
  CHECK(again.candidates.front().evaluation.total == r.candidates.front().evaluation.total);

  // A second registry that has the seeder already: refused by name.
  CHECK_THROWS_AS(plugins.add_seeders_to(registry), InputError);
}

TEST_CASE("plugins: a plugin built for another sprout version is refused before it registers") {
  check_refused(faulty_plugin("wrong_version"),
                {"built for sprout 0.0.1", std::string("this is sprout ") + kVersion, "rebuild"});
}

TEST_CASE("plugins: files that are no plugins are refused") {
  sprout::test::TempDir dir;
  check_refused(dir.file("missing.so"), {"does not exist"});
  check_refused(dir.path(), {"is a folder"});
  check_refused(dir.write("text.so", "not a library\n"), {"is not a loadable shared library"});
  check_refused(faulty_plugin("no_entry"), {"is not a sprout plugin", "sprout_plugin_entry"});
}

TEST_CASE("plugins: a term named like a built-in one is refused") {
  check_refused(faulty_plugin("duplicate_term"), {"failed to register", "'length'"});
}
