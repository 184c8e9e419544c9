// `eval --path FILE --resample [--samples N]`: the path resampled by arc length to N waypoints
// before it is scored (Z4 sums over waypoints, so N changes it); --samples alone is refused for a
// path rather than ignored.
#include <doctest/doctest.h>

#include "cli_runner.hpp"

using namespace sprout::test;

TEST_CASE("eval --resample: a path is scored at N points only when asked") {
  TempDir dir;
  const std::string csv = quoted(dir.file("path.csv").string());
  REQUIRE(run_sprout(dir, "plan --iterations 10 --refine none --seed 2 -q --out " +
                              quoted(dir.file("r.json").string()) + " --csv " + csv)
              .code == 0);
  const Run own = run_sprout(dir, "eval --path " + csv + " -q");
  REQUIRE(own.code == 0);
  const json at100 = parse_json(own.out);
  CHECK(at100.at("waypoints") == 100);
  CHECK_FALSE(at100.contains("resampled_from"));

  check_bad_input(run_sprout(dir, "eval --path " + csv + " --samples 11"),
                  {"--samples", "--resample"});
  check_bad_input(run_sprout(dir, "eval --straight --resample"), {"--resample", "--path"});

  const Run r11 = run_sprout(dir, "eval --path " + csv + " --resample --samples 11");
  REQUIRE(r11.code == 0);
  CHECK(contains(r11.err, "11 waypoints, resampled from 100"));
  const json at11 = parse_json(r11.out);
  CHECK(at11.at("waypoints") == 11);
  CHECK(at11.at("resampled_from") == 100);
  // Fewer points cut the corners a little (shorter) and have fewer turns to sum in Z4.
  const double length100 = at100.at("cost").at("length").get<double>();
  const double length11 = at11.at("cost").at("length").get<double>();
  CHECK(length11 <= length100 + 1e-9);
  CHECK(length11 > 0.9 * length100);
  CHECK(at11.at("cost").at("maneuver").get<double>() !=
        doctest::Approx(at100.at("cost").at("maneuver").get<double>()));

  // Without --samples, the scenario's N (100): the same number of points, spaced evenly.
  const json even = parse_json(run_sprout(dir, "eval --path " + csv + " --resample -q").out);
  CHECK(even.at("waypoints") == 100);
  CHECK(even.at("resampled_from") == 100);
}
