// The command line as a whole: help for every command, --version, list with cost terms, --json
// and --quiet, weights and samples from the command line.
#include <doctest/doctest.h>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {
const char* const kCommands[] = {"validate", "eval", "plan", "bench", "list", "pareto", "help"};
}

TEST_CASE("cli: sprout help, sprout COMMAND --help and sprout help COMMAND") {
  TempDir dir;
  const Run top = run_sprout(dir, "help");
  check_clean(top);
  CHECK(top.code == 0);
  for (const char* command : kCommands) CHECK(contains(top.out, command));
  CHECK(run_sprout(dir, "--help").out == top.out);
  for (const char* command : kCommands) {
    CAPTURE(command);
    const Run a = run_sprout(dir, std::string(command) + " --help");
    const Run b = run_sprout(dir, std::string("help ") + command);
    check_clean(a);
    CHECK(a.code == 0);
    CHECK(b.code == 0);
    CHECK(contains(a.out, "Usage"));
    if (std::string(command) != "help") CHECK(a.out == b.out);
  }
  const Run plan = run_sprout(dir, "help plan");
  for (const char* option : {"--seeder", "--refine", "--time-limit", "--weights", "--weight",
                             "--samples", "--json", "--quiet", "--csv", "--svg", "--plan", "--wpl",
                             "--geojson", "--thin", "--altitude-frame", "--out"}) {
    CAPTURE(option);
    CHECK(contains(plan.out, option));
  }
  check_bad_input(run_sprout(dir, "help plann"), {"help", "plann"});
}

TEST_CASE("cli: --version names the version") {
  TempDir dir;
  const Run r = run_sprout(dir, "--version");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(r.out.rfind("sprout ", 0) == 0);
  CHECK(contains(r.out, "."));
}

TEST_CASE("cli: list shows seeders, refiners and cost terms with defaults and ranges") {
  TempDir dir;
  const Run text = run_sprout(dir, "list");
  check_clean(text);
  CHECK(contains(text.out, "cost terms"));
  for (const char* term : {"length", "altitude", "threat", "maneuver"})
    CHECK(contains(text.out, term));
  const json j = parse_json(run_sprout(dir, "list --json").out);
  REQUIRE(j.at("cost_terms").size() == 4);
  for (const auto& t : j.at("cost_terms")) {
    CHECK(t.at("default_weight") == 1.0);
    CHECK(t.at("min_weight") == 0);
    CHECK_FALSE(t.at("description").get<std::string>().empty());
  }
  CHECK(j.at("seeders").size() >= 5);
  CHECK(j.at("refiners").size() >= 2);
  for (const auto& s : j.at("seeders")) {
    for (const auto& o : s.at("options")) {
      CHECK(o.at("min").get<double>() <= o.at("default").get<double>());
      CHECK(o.at("default").get<double>() <= o.at("max").get<double>());
    }
  }
}

TEST_CASE("cli: --json puts the result, and only it, on stdout, --quiet silences the summary") {
  TempDir dir;
  const std::string plan = "plan --iterations 10 --refine none --seed 4";
  const Run both = run_sprout(dir, plan + " --json --out " + quoted(dir.file("r.json").string()));
  check_clean(both);
  REQUIRE(both.code == 0);
  CHECK(parse_json(both.out) == parse_json(read_text(dir.file("r.json"))));
  CHECK(contains(both.err, "feasible, Z = "));
  const Run quiet = run_sprout(dir, plan + " --json --quiet");
  CHECK(quiet.code == 0);
  CHECK(quiet.err.empty());
  CHECK(parse_json(quiet.out).at("status") == "feasible");
  // With --out and no --json, stdout stays empty.
  const Run file_only = run_sprout(dir, plan + " --out " + quoted(dir.file("s.json").string()));
  CHECK(file_only.out.empty());
  // Errors are printed even with --quiet.
  check_bad_input(run_sprout(dir, plan + " --quiet --seeder nope"), {"--seeder", "nope"});
}

TEST_CASE("cli: weights and samples from the command line override the scenario") {
  TempDir dir;
  const std::string plan = "plan --iterations 10 --refine none --seed 4 -q";
  const json plain = parse_json(run_sprout(dir, plan).out);
  const json weighted = parse_json(run_sprout(dir, plan + " --weights 1,1,2,5").out);
  CHECK(weighted.at("weights") ==
        json{{"length", 1.0}, {"altitude", 1.0}, {"threat", 2.0}, {"maneuver", 5.0}});
  const json one = parse_json(run_sprout(dir, plan + " --weight maneuver=5 --weight threat=2").out);
  CHECK(one.at("weights") == weighted.at("weights"));
  CHECK(one.at("cost").at("total") == weighted.at("cost").at("total"));
  // Z is the weighted sum of the terms it reports.
  const json& c = weighted.at("cost");
  CHECK(c.at("total").get<double>() ==
        doctest::Approx(c.at("length").get<double>() + c.at("altitude").get<double>() +
                        2 * c.at("threat").get<double>() + 5 * c.at("maneuver").get<double>())
            .epsilon(1e-9));
  CHECK(plain.at("weights").at("maneuver") == 1.0);

  const json fifty = parse_json(run_sprout(dir, plan + " --samples 50").out);
  CHECK(fifty.at("path").size() == 50);
  const Run eval = run_sprout(dir, "eval --straight --samples 30 --weights 2,1,1,1");
  CHECK(parse_json(eval.out).at("waypoints") == 30);
  CHECK(parse_json(eval.out).at("weights").at("length") == 2.0);

  const std::string out = " --out " + quoted(dir.file("r.json").string());
  check_bad_input(run_sprout(dir, plan + " --weights 1,2" + out), {"--weights", "4"});
  check_bad_input(run_sprout(dir, plan + " --weights 1,2,x,4" + out), {"--weights", "x"});
  check_bad_input(run_sprout(dir, plan + " --weight threat=-1" + out), {"--weight", ">= 0"});
  check_bad_input(run_sprout(dir, plan + " --weight threats=1" + out), {"--weight", "threats"});
  check_bad_input(run_sprout(dir, plan + " --weight threat" + out), {"--weight", "name=value"});
  check_bad_input(run_sprout(dir, plan + " --samples 1" + out), {"--samples"});
  check_bad_input(run_sprout(dir, plan + " --samples 100000000" + out), {"--samples", "100000"});
  check_no_output_file(dir, "r.json");
}

TEST_CASE("cli: --time-limit bounds the whole plan and says the time ran out") {
  TempDir dir;
  const Run r = run_sprout(dir, "plan --iterations 10000000 --time-limit 0.5 --json -q");
  check_clean(r);
  const json j = parse_json(r.out);
  CHECK(j.at("stop_reason") == "time");
  CHECK(j.at("iterations").get<long>() < 10000000);
}
