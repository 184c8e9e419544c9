// Small option fixes of the command line: whole numbers are refused when negative, a boolean
// setting reads as `sprout list` shows it, a refiner's setting is named as written, "-" is stdout
// for --csv as for --out, and a cylinder's centre has two values.
#include <doctest/doctest.h>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {
const std::string kQuickPlan = "plan --iterations 5 --refine none -q ";
}

TEST_CASE("option fixes: a negative count or seed is refused, not wrapped") {
  TempDir dir;
  const std::string out = " --out " + quoted(dir.file("r.json").string());
  check_bad_input(run_sprout(dir, "plan --seed -1" + out), {"--seed", "whole number", "'-1'"});
  check_no_output_file(dir, "r.json");
  check_bad_input(run_sprout(dir, "plan --iterations -5" + out), {"--iterations", "'-5'"});
  check_bad_input(run_sprout(dir, "bench --runs -2"), {"--runs", "whole number"});
  check_bad_input(run_sprout(dir, "eval --straight --samples -3"), {"--samples", "'-3'"});
  check_bad_input(run_sprout(dir, "plan --seed 99999999999999999999" + out),
                  {"--seed", "at most 18446744073709551615"});
  // Decimal, whatever the leading zeros (strtoull alone would read 010 as octal 8).
  const Run r = run_sprout(dir, kQuickPlan + "--seed 010 --json");
  REQUIRE(r.code == 0);
  CHECK(parse_json(r.out).at("seed") == 10);
}

TEST_CASE("option fixes: --set takes on/off, yes/no, true/false for a boolean, one message") {
  TempDir dir;
  for (const char* word : {"on", "yes", "true", "1"}) {
    CAPTURE(word);
    const Run r = run_sprout(dir, kQuickPlan + "--seeder pgpp --json --set smoothing=" + word);
    REQUIRE(r.code == 0);
    CHECK(parse_json(r.out).at("options").at("smoothing") == true);
  }
  const Run off = run_sprout(dir, kQuickPlan + "--seeder pgpp --json --set smoothing=no");
  REQUIRE(off.code == 0);
  CHECK(parse_json(off.out).at("options").at("smoothing") == false);
  check_bad_input(run_sprout(dir, kQuickPlan + "--seeder pgpp --set smoothing=maybe"),
                  {"--set smoothing", "on or off", "'maybe'"});
}

TEST_CASE("option fixes: a refiner's setting is named as the user wrote it") {
  TempDir dir;
  check_bad_input(run_sprout(dir, "plan --refine nlopt --set refine.nonesuch=1"),
                  {"--set refine.nonesuch", "unknown option"});
  if (!contains(run_sprout(dir, "list").out, "ipopt")) return;  // built without Ipopt
  check_bad_input(run_sprout(dir, "plan --refine ipopt --set refine.xtol_rel=1e-3"),
                  {"--set refine.xtol_rel"});
}

TEST_CASE("option fixes: --csv - is stdout, like --out -, and stdout is given once") {
  TempDir dir;
  const Run plan =
      run_sprout(dir, kQuickPlan + "--csv - --out " + quoted(dir.file("r.json").string()));
  REQUIRE(plan.code == 0);
  const auto lines = lines_of(plan.out);
  REQUIRE(lines.size() == 101);
  CHECK(lines[0] == "x,y,z");
  CHECK(parse_json(read_text(dir.file("r.json"))).at("path").size() == 100);
  CHECK_FALSE(std::filesystem::exists(dir.file("-")));

  const Run eval =
      run_sprout(dir, "eval --straight -q --csv - --out " + quoted(dir.file("e.json").string()));
  REQUIRE(eval.code == 0);
  CHECK(lines_of(eval.out).size() == 101);

  check_bad_input(run_sprout(dir, kQuickPlan + "--csv -"), {"--csv", "stdout", "--out FILE"});
  check_bad_input(
      run_sprout(dir, kQuickPlan + "--csv - --json --out " + quoted(dir.file("s.json").string())),
      {"--csv", "stdout"});
  check_no_output_file(dir, "s.json");
  check_bad_input(run_sprout(dir, "eval --straight --out - --csv -"), {"--csv", "stdout"});
}

TEST_CASE("option fixes: a cylinder given a 3-value centre is refused naming the field") {
  TempDir dir;
  const auto file = dir.write("cylinder.json", R"({"threats": [
      {"shape": "cylinder", "center": [500, 500, 300], "radius": 20}]})");
  check_bad_input(run_sprout(dir, "validate " + quoted(file.string())),
                  {"threats[0].center", "[x, y]", "3 values"});
}
