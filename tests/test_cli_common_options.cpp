// The options every command shares (cli/common_options.hpp): --quiet, --json, --out and --plugin
// exist on each command with the meaning docs/cli.md gives them.
#include <doctest/doctest.h>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {

const char* const kCommandsWithCommonOptions[] = {"validate", "eval", "plan",
                                                  "bench",    "list", "pareto"};

// pareto needs pagmo2; a build without it refuses the command, and its cases are skipped. The
// probe is refused either way (a population of 3), so it costs nothing.
bool has_pareto(const TempDir& dir) {
  const Run probe =
      run_sprout(dir, "pareto --population 3 --out " + quoted(dir.file("probe").string()));
  return !contains(probe.err, "built without pagmo2");
}

}  // namespace

TEST_CASE("common options: every command lists --quiet, -q, --json, --out and --plugin") {
  TempDir dir;
  for (const char* command : kCommandsWithCommonOptions) {
    CAPTURE(command);
    const Run help = run_sprout(dir, std::string(command) + " --help");
    check_clean(help);
    CHECK(help.code == 0);
    CHECK(contains(help.out, "Common options"));
    for (const char* option : {"--quiet", "-q", "--json", "--out", "--plugin"}) {
      CAPTURE(option);
      CHECK(contains(help.out, option));
    }
  }
}

TEST_CASE("common options: eval --out still prints the summary, --quiet silences it") {
  TempDir dir;
  const std::string report = quoted(dir.file("report.json").string());
  const Run r = run_sprout(dir, "eval paper --straight --out " + report);
  check_clean(r);
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  const auto lines = lines_of(r.err);
  REQUIRE(lines.size() == 1);
  CHECK(contains(lines[0], "eval on 'paper' (100 waypoints): not feasible"));
  CHECK(contains(lines[0], "length 993.7"));
  CHECK(parse_json(read_text(dir.file("report.json"))).at("feasible") == false);

  const Run q = run_sprout(dir, "eval paper --straight -q --json --out " + report);
  check_clean(q);
  CHECK(q.code == 0);
  CHECK(q.err.empty());
  CHECK(parse_json(q.out) == parse_json(read_text(dir.file("report.json"))));

  // A feasible path's summary gives Z.
  const std::string plan = quoted(dir.file("plan.json").string());
  REQUIRE(run_sprout(dir, "plan --iterations 10 --refine none --seed 4 -q --out " + plan).code ==
          0);
  const Run z = run_sprout(dir, "eval --path " + plan + "");
  CHECK(z.code == 0);
  CHECK(contains(z.err, "feasible, Z = "));
  CHECK(parse_json(z.out).at("feasible") == true);
}

TEST_CASE("common options: bench -q --json gives bench.json on stdout and nothing on stderr") {
  TempDir dir;
  const Run r =
      run_sprout(dir, "bench paper --seeders pso --runs 1 --iterations 3 -q --json --out " +
                          quoted(dir.file("b").string()));
  check_clean(r);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  CHECK(parse_json(r.out) == parse_json(read_text(dir.file("b") / "bench.json")));
  const Run loud = run_sprout(dir, "bench paper --seeders pso --runs 1 --iterations 3 --out " +
                                       quoted(dir.file("c").string()));
  CHECK(loud.code == 0);
  CHECK(contains(loud.out, "| pso"));
  CHECK(contains(loud.err, "bench: wrote"));
  check_bad_input(run_sprout(dir, "bench paper --out -"), {"--out", "--json"});
  check_bad_input(run_sprout(dir, "bench paper --html -"), {"--html", "stdout"});
}

TEST_CASE("common options: validate and list write their JSON with --out, quietly with -q") {
  TempDir dir;
  const Run text = run_sprout(dir, "validate paper -q");
  check_clean(text);
  CHECK(text.code == 0);
  CHECK(contains(text.out, "scenario 'paper' is valid"));
  const Run out = run_sprout(dir, "validate paper --out " + quoted(dir.file("v.json").string()));
  CHECK(out.code == 0);
  CHECK(out.out.empty());
  CHECK(contains(out.err, "scenario 'paper' is valid; wrote"));
  CHECK(parse_json(read_text(dir.file("v.json"))).at("valid") == true);
  CHECK(run_sprout(dir, "validate paper -q --out " + quoted(dir.file("w.json").string())).err ==
        "");
  CHECK(parse_json(run_sprout(dir, "validate paper --out -").out).at("valid") == true);

  const Run list = run_sprout(dir, "list --out " + quoted(dir.file("l.json").string()));
  CHECK(list.code == 0);
  CHECK(list.out.empty());
  CHECK(contains(list.err, "list: wrote"));
  CHECK(parse_json(read_text(dir.file("l.json"))).at("cost_terms").size() == 4);
  check_bad_input(run_sprout(dir, "list --out " + quoted(dir.file("no/such/l.json").string())),
                  {"--out", "does not exist"});
}

TEST_CASE("common options: pareto -q is silent, --json prints front.json, --plugin is refused") {
  TempDir dir;
  if (!has_pareto(dir)) {
    MESSAGE("SKIPPED: sprout was built without pagmo2");
    return;
  }
  const std::string front = quoted(dir.file("front").string());
  const Run r =
      run_sprout(dir, "pareto paper --population 8 --generations 2 -q --json --out " + front);
  check_clean(r);
  CHECK((r.code == 0 || r.code == 1));
  CHECK(r.err.empty());
  CHECK(parse_json(r.out) == parse_json(read_text(dir.file("front") / "front.json")));
  check_bad_input(run_sprout(dir, "pareto paper --plugin x.so --out " + front), {"--plugin"});
  check_bad_input(run_sprout(dir, "pareto paper --out -"), {"--out", "--json"});
}
