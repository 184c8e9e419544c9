// `sprout plan` as a user runs it: exit codes, the result JSON, the summary, bad options.
#include <doctest/doctest.h>

#include <cmath>

#include "cli_runner.hpp"
#include "scenario_fixtures.hpp"

using namespace sprout::test;

TEST_CASE("plan cli: the built-in scenario gives a feasible path and a complete result") {
  TempDir dir;
  const Run r = run_sprout(
      dir, "plan --iterations 30 --seed 3 --out " + quoted(dir.file("result.json").string()));
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(r.out.empty());  // the result went to the file
  CHECK(contains(r.err, "mspgpp + nlopt:LD_SLSQP on 'paper' (seed 3): feasible"));
  CHECK(contains(r.err, "; refined from the candidate of iteration "));
  CHECK_FALSE(contains(r.err, "polished"));  // 12 control points for 100 waypoints: no polish
  const json j = parse_json(read_text(dir.file("result.json")));
  CHECK(j.at("status") == "feasible");
  CHECK(j.at("feasible") == true);
  CHECK(j.at("seeder") == "mspgpp");
  CHECK(j.at("seed") == 3);
  REQUIRE(j.at("path").size() == 100);
  CHECK(j.at("path").front() == json::array({100.0, 100.0, 300.0}));
  CHECK(j.at("control_points").size() >= 12);           // the candidate's own spline: 12 or more
  CHECK(j.at("route").get<std::string>().size() == 4);  // one symbol per threat of Table 1
  CHECK(j.at("seed_route").is_string());
  CHECK(j.at("history").size() == 30);
  CHECK(j.at("iterations") == 30);
  CHECK(j.at("iterations_to_best").get<int>() >= 1);
  CHECK(j.at("evaluations").get<int>() >= 1);
  // Every clock reading is in one object, so that the rest is the same for the same seed.
  CHECK(j.at("timing_ms").at("total").get<double>() > 0);
  CHECK(j.at("timing_ms").at("seed").get<double>() > 0);
  CHECK(j.at("timing_ms").at("refine_candidates").size() ==
        j.at("stages")[1].at("candidates").size());
  CHECK(j.at("options").at("avoidance_cone") == true);
  CHECK(std::isfinite(j.at("cost").at("total").get<double>()));
  // Two stages: the seeding (whose history ends at its cost) and the refinement, which never
  // returns a path worse than the seed.
  REQUIRE(j.at("stages").size() == 2);
  const json& seed = j.at("stages")[0];
  const json& refine = j.at("stages")[1];
  CHECK(seed.at("stage") == "seed");
  CHECK(refine.at("stage") == "refine");
  CHECK(refine.at("method") == "nlopt:LD_SLSQP");
  CHECK(j.at("history").back().get<double>() == seed.at("cost").get<double>());
  CHECK(j.at("cost").at("total").get<double>() == refine.at("cost").get<double>());
  CHECK(refine.at("cost").get<double>() <= seed.at("cost").get<double>());
  CHECK(refine.at("candidates").size() >= 1);
  for (const auto& c : refine.at("candidates")) {
    CHECK(c.at("after").get<double>() <= c.at("before").get<double>());
    CHECK_FALSE(c.at("status").get<std::string>().empty());
  }
  // The refiner started from the control-point shortcut of the seeds: between the two in cost.
  const json& shortcut = refine.at("shortcut");
  CHECK(shortcut.at("status") == "ok");
  CHECK(shortcut.at("evaluations").get<int>() >= 1);
  CHECK(shortcut.at("cost").get<double>() <= seed.at("cost").get<double>());
  CHECK(refine.at("cost").get<double>() <= shortcut.at("cost").get<double>());
  CHECK(j.at("timing_ms").contains("shortcut"));
  CHECK(j.at("seed_path").size() == 100);
}

TEST_CASE("plan cli: the result evaluates to the same cost with `sprout eval`") {
  TempDir dir;
  const auto result = dir.file("result.json");
  Run r =
      run_sprout(dir, "plan paper --seeder pgpp --iterations 20 --out " + quoted(result.string()));
  check_clean(r);
  REQUIRE(r.code == 0);
  const json planned = parse_json(read_text(result));
  r = run_sprout(dir, "eval paper --path " + quoted(result.string()));
  check_clean(r);
  REQUIRE(r.code == 0);
  const json evaluated = parse_json(r.out);
  CHECK(evaluated.at("cost").at("total").get<double>() ==
        doctest::Approx(planned.at("cost").at("total").get<double>()).epsilon(1e-12));
}

TEST_CASE("plan cli: the same seed gives the same path, options are set by name") {
  TempDir dir;
  // Unsmoothed paths are splines of up to N control points, slow to refine: the seeds alone.
  const std::string args = "plan --iterations 10 --seed 5 --set step=25 --set smoothing=off";
  Run a = run_sprout(dir, args + " --refine none");
  Run b = run_sprout(dir, args + " --refine none");
  check_clean(a);
  REQUIRE(a.code == 0);
  const json ja = parse_json(a.out), jb = parse_json(b.out);
  CHECK(ja.at("path") == jb.at("path"));
  CHECK(ja.at("options").at("step") == 25.0);
  CHECK(ja.at("options").at("smoothing") == false);
}

TEST_CASE("plan cli: an unreachable target exits 1 with a result that says why") {
  TempDir dir;
  const auto scenario = dir.write("walled.json", json{{"threats", walled_in_threats()}}.dump());
  const auto out = dir.file("result.json");
  const Run r = run_sprout(
      dir, "plan " + quoted(scenario.string()) + " --iterations 5 --out " + quoted(out.string()));
  check_clean(r);
  CHECK(r.code == 1);
  CHECK(contains(r.err, "no feasible path"));
  const json j = parse_json(read_text(out));
  CHECK(j.at("status") == "no feasible path");
  CHECK(j.at("feasible") == false);
  CHECK_FALSE(j.at("message").get<std::string>().empty());
  CHECK(j.at("iterations") == 5);
}

TEST_CASE("plan cli: bad options exit 2 naming the option, with no output file") {
  TempDir dir;
  const std::string out = " --out " + quoted(dir.file("r.json").string());
  check_bad_input(run_sprout(dir, "plan --seeder mspgp" + out), {"--seeder", "mspgpp"});
  check_bad_input(run_sprout(dir, "plan --set stepp=3" + out), {"--set stepp", "step"});
  check_bad_input(run_sprout(dir, "plan --set step=-1" + out), {"--set step", "must be in"});
  check_bad_input(run_sprout(dir, "plan --set step" + out), {"--set", "name=value"});
  check_bad_input(run_sprout(dir, "plan --iterations 0" + out), {"--iterations"});
  check_bad_input(run_sprout(dir, "plan --candidates 0" + out), {"--candidates"});
  check_bad_input(run_sprout(dir, "plan --threads 257" + out), {"--threads", "256"});
  check_bad_input(run_sprout(dir, "plan --control-points 3 --degree 3" + out),
                  {"--control-points"});
  check_bad_input(run_sprout(dir, "plan --refine nlopt:LD_FOO" + out), {"--refine"});
  check_bad_input(run_sprout(dir, "plan --refine none --set refine.margin=1" + out), {"--set"});
  check_bad_input(run_sprout(dir, "plan --set refine.nonesuch=1" + out), {"--set refine.nonesuch"});
  check_no_output_file(dir, "r.json");
}

TEST_CASE("plan cli: sprout list shows every seeder with its options") {
  TempDir dir;
  Run r = run_sprout(dir, "list");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "mspgpp"));
  CHECK(contains(r.out, "pgpp"));
  CHECK(contains(r.out, "avoidance_cone"));
  r = run_sprout(dir, "list --json");
  const json j = parse_json(r.out);
  REQUIRE(j.at("seeders").size() >= 2);
  for (const auto& seeder : j.at("seeders")) {
    CAPTURE(seeder.at("name"));
    CHECK_FALSE(seeder.at("options").empty());
    for (const auto& o : seeder.at("options")) {
      CHECK(o.at("default").get<double>() >= o.at("min").get<double>());
      CHECK(o.at("default").get<double>() <= o.at("max").get<double>());
    }
  }
}
