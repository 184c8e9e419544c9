// `--plugin FILE` on plan, eval, bench and list: the example plugin's term and seeder appear
// wherever the built-in ones do; a plugin that cannot be used is one clean error line (exit 2).
#include <doctest/doctest.h>

#include <filesystem>

#include "cli_runner.hpp"
#include "sprout/base/version.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

using namespace sprout::test;

namespace {

const std::string kPlugin = quoted(SPROUT_EXAMPLE_PLUGIN);

std::string faulty_plugin(const std::string& fault) {
  return (std::filesystem::path(SPROUT_TEST_PLUGIN_DIR) /
          ("libsprout_test_plugin_" + fault + ".so"))
      .string();
}

}  // namespace

TEST_CASE("plugin cli: list shows the plugin's seeder and cost term") {
  TempDir dir;
  const Run r = run_sprout(dir, "list --json --plugin " + kPlugin);
  check_clean(r);
  REQUIRE(r.code == 0);
  const json j = parse_json(r.out);
  bool seeder = false, term = false;
  for (const auto& s : j.at("seeders")) seeder |= s.at("name") == "detour";
  for (const auto& t : j.at("cost_terms")) {
    if (t.at("name") == "climb_energy") {
      term = true;
      CHECK(t.at("plugin") == "example");
      CHECK(t.at("default_weight") == 10.0);
    }
  }
  CHECK(seeder);
  CHECK(term);
  REQUIRE(j.at("plugins").size() == 1);
  CHECK(j.at("plugins")[0].at("name") == "example");

  const Run text = run_sprout(dir, "list --plugin " + kPlugin);
  CHECK(text.code == 0);
  CHECK(contains(text.out, "detour: random sideways detours"));
  CHECK(contains(text.out, "(plugin example)"));
}

TEST_CASE("plugin cli: plan with the plugin's seeder, refined, its term weighted by --weight") {
  TempDir dir;
  const Run r =
      run_sprout(dir, "plan paper --plugin " + kPlugin +
                          " --seeder detour --iterations 80 --seed 5 --weight climb_energy=4 "
                          "--candidates 2 --quiet");
  check_clean(r);
  REQUIRE(r.code == 0);
  const json j = parse_json(r.out);
  CHECK(j.at("seeder") == "detour");
  CHECK(j.at("refiner") == "nlopt:LD_SLSQP");
  CHECK(j.at("feasible") == true);
  CHECK(j.at("weights").at("climb_energy") == 4.0);
  CHECK(j.at("cost").at("climb_energy").get<double>() >= 0.0);
  CHECK(j.at("options").at("max_offset") == 400.0);
}

TEST_CASE("plugin cli: eval and bench see the plugin's term and seeder") {
  TempDir dir;
  const Run e = run_sprout(dir, "eval paper --straight --plugin " + kPlugin);
  check_clean(e);
  REQUIRE(e.code == 0);
  const json j = parse_json(e.out);
  CHECK(j.at("weights").at("climb_energy") == 10.0);
  CHECK(j.at("cost").at("climb_energy") == 0.0);  // 300 m down to 250 m: no climb

  const Run b = run_sprout(
      dir, "bench paper --plugin " + kPlugin + " --seeders detour --runs 2 --iterations 20");
  check_clean(b);
  CHECK(b.code == 0);
  CHECK(contains(b.out, "detour"));
}

// bench without --seeders: sprout's own seeders, then every seeder a --plugin registers.
TEST_CASE("plugin cli: bench's default seeders are the built-in ones, then the plugin's") {
  TempDir dir;
  std::string builtin;  // "mspgpp,pgpp,..." from the library's registry
  for (const auto& name : sprout::builtin_seeder_registry().names()) {
    builtin += (builtin.empty() ? "" : ",") + name;
  }
  auto seeders_of = [](const Run& r) {
    const json report = parse_json(r.out);  // named: the loop must not outlive it
    std::string names;
    for (const auto& s : report.at("summaries")) {
      names += (names.empty() ? "" : ",") + s.at("seeder").get<std::string>();
    }
    return names;
  };
  const std::string bench = "bench paper --runs 1 --iterations 3 --threads 1 --json -q";
  const Run plain = run_sprout(dir, bench);
  check_clean(plain);
  REQUIRE(plain.code == 0);
  CHECK(seeders_of(plain) == builtin);
  const Run with_plugin = run_sprout(dir, bench + " --plugin " + kPlugin);
  check_clean(with_plugin);
  REQUIRE(with_plugin.code == 0);
  CHECK(seeders_of(with_plugin) == builtin + ",detour");  // the example plugin's seeder
  // bench --help names the same default list, in that order.
  const Run help = run_sprout(dir, "bench --help");
  CAPTURE(help.out);
  CHECK(contains(help.out, builtin));
}

TEST_CASE("plugin cli: a plugin that cannot be used is refused with one line naming --plugin") {
  TempDir dir;
  check_bad_input(run_sprout(dir, "plan --plugin " + quoted(faulty_plugin("wrong_version"))),
                  {"--plugin", "built for sprout 0.0.1", sprout::kVersion});
  check_bad_input(run_sprout(dir, "list --plugin " + quoted(dir.file("nothing.so").string())),
                  {"--plugin", "does not exist"});
  check_bad_input(run_sprout(dir, "eval --straight --plugin " + quoted(faulty_plugin("no_entry"))),
                  {"--plugin", "not a sprout plugin"});
  check_bad_input(run_sprout(dir, "bench --plugin " + quoted(faulty_plugin("duplicate_term"))),
                  {"--plugin", "'length'"});
  // A misspelt term: the message lists the plugin's term among the known ones.
  check_bad_input(run_sprout(dir, "plan --plugin " + kPlugin + " --weight climbenergy=1"),
                  {"--weight", "climb_energy"});
}
