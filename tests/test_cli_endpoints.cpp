// --start and --target (cli/endpoint_options.hpp): the scenario's endpoints replaced from the
// command line on every command that takes a scenario, checked as a scenario file's are, in the
// same words, naming the option; and the library's move_endpoints under them.
#include <doctest/doctest.h>

#include "cli_runner.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/scenario/scenario_endpoints.hpp"

using namespace sprout::test;

namespace {

const std::string kQuickPlanWithEndpoints = "plan --iterations 5 --refine none -q --json ";

}  // namespace

TEST_CASE("endpoints: move_endpoints places z absolutely or above the terrain, then validates") {
  sprout::Scenario s = *paper();
  sprout::move_endpoints(s, sprout::EndpointPlacement{200, 150, 320, false}, std::nullopt);
  CHECK(s.start == sprout::Vec3(200, 150, 320));
  CHECK(s.target == paper()->target);
  sprout::move_endpoints(s, std::nullopt, sprout::EndpointPlacement{800, 700, 150, true});
  CHECK(s.target.x() == 800);
  CHECK(s.target.z() == doctest::Approx(150 + s.ground(800, 700)));
  // Refused in the scenario file's words; the scenario is left as it was.
  const sprout::Scenario before = s;
  try {
    sprout::move_endpoints(s, sprout::EndpointPlacement{2000, 150, 320, false}, std::nullopt);
    FAIL("a start outside the box was accepted");
  } catch (const sprout::InputError& e) {
    CHECK(e.field() == "start");
    CHECK(contains(e.problem(), "outside the bounds box"));
  }
  CHECK(s.start == before.start);
}

TEST_CASE("endpoints: plan, eval and validate take --start and --target") {
  TempDir dir;
  const Run plan =
      run_sprout(dir, kQuickPlanWithEndpoints + "--start 150,120,310 --target 800,700,agl=150");
  REQUIRE(plan.code == 0);
  const json result = parse_json(plan.out);
  const json& path = result.at("path");
  CHECK(path.front() == json::array({150.0, 120.0, 310.0}));
  CHECK(path.back().at(0) == 800.0);
  CHECK(path.back().at(1) == 700.0);
  const double ground = paper()->ground(800, 700);
  CHECK(path.back().at(2).get<double>() == doctest::Approx(ground + 150));

  const Run eval = run_sprout(dir, "eval --straight --json -q --start 150,120,310");
  REQUIRE(eval.code == 0);
  CHECK(parse_json(eval.out).contains("feasible"));

  const Run validate = run_sprout(dir, "validate --start 150,120,310");
  REQUIRE(validate.code == 0);
  CHECK(contains(validate.out, "start    (150.000, 120.000, 310.000)"));
  CHECK(contains(validate.out, "target (850.000, 750.000, 250.000)"));
}

TEST_CASE("endpoints: bench moves the endpoints of its scenarios") {
  TempDir dir;
  const Run bench = run_sprout(dir,
                               "bench --seeders mspgpp --runs 1 --iterations 3 -q "
                               "--start 150,120,310 --out " +
                                   quoted(dir.file("b").string()));
  CAPTURE(bench.err);
  REQUIRE(bench.code == 0);
  const Run bad = run_sprout(dir,
                             "bench --seeders mspgpp --runs 1 --iterations 3 -q "
                             "--target 2000,750,250 --out " +
                                 quoted(dir.file("c").string()));
  check_bad_input(bad, {"--target", "(2000, 750, 250) is outside the bounds box"});
}

TEST_CASE("endpoints: bad --start and --target are one message naming the option, exit 2") {
  TempDir dir;
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"--start 1,2", {"--start", "X,Y,Z", "X,Y,agl=H", "'1,2'"}},
      {"--start 1,2,3,4", {"--start", "X,Y,Z", "'1,2,3,4'"}},
      {"--start a,2,300", {"--start", "'a' is not a finite number"}},
      {"--target 850,750,agl=", {"--target", "'' is not a finite number"}},
      {"--target 850,750,inf", {"--target", "'inf' is not a finite number"}},
      {"--start 2000,100,300", {"--start", "(2000, 100, 300) is outside the bounds box"}},
      {"--start 100,100,50", {"--start", "altitude 50, outside altitude [100, 400]"}},
      {"--start 400,450,300", {"--start", "inside the hard radius", "threats[0]"}},
      {"--target 445,415,agl=2", {"--target", "below the terrain", "safe radius"}},
      {"--start 850,750,250", {"--start", "must differ from the target", "(850, 750, 250)"}},
      {"--target 100,100,300", {"--target", "must differ from start"}},
  };
  // Not a structured binding: clang 14 cannot capture one in CAPTURE's lambda.
  for (const auto& entry : cases) {
    const std::string& args = entry.first;
    const std::vector<std::string>& words = entry.second;
    for (const char* command : {"plan", "eval --straight", "validate"}) {
      CAPTURE(args);
      CAPTURE(command);
      check_bad_input(run_sprout(dir, std::string(command) + " " + args), words);
    }
  }
}

TEST_CASE("endpoints: pareto takes --start and refuses a bad one as the others do") {
  TempDir dir;
  const Run r =
      run_sprout(dir, "pareto --population 8 --generations 1 --start 2000,100,300 --out " +
                          quoted(dir.file("front").string()));
  if (contains(r.err, "built without pagmo2")) return;  // no pareto in this build
  check_bad_input(r, {"--start", "(2000, 100, 300) is outside the bounds box"});
}
