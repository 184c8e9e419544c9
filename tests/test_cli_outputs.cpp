// The files `sprout plan` and `sprout eval` write for a path: --csv, --svg and the mission files
// (--plan, --wpl, --geojson) with --thin and --altitude-frame; all or none of them.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli_runner.hpp"
#include "scenario_fixtures.hpp"
#include "svg_render.hpp"

using namespace sprout::test;

namespace {

std::string geo_example() {
  return quoted(SPROUT_SOURCE_DIR "/examples/scenarios/paper-geo.json");
}

std::string in(const TempDir& dir, const std::string& name) {
  return quoted(dir.file(name).string());
}

}  // namespace

TEST_CASE("cli outputs: plan writes the result, the waypoints and the figure together") {
  TempDir dir;
  const Run r = run_sprout(dir, "plan --iterations 30 --seed 2 --out " + in(dir, "r.json") +
                                    " --csv " + in(dir, "p.csv") + " --svg " + in(dir, "p.svg"));
  check_clean(r);
  REQUIRE(r.code == 0);
  const json result = parse_json(read_text(dir.file("r.json")));
  const auto lines = lines_of(read_text(dir.file("p.csv")));
  REQUIRE(lines.size() == 1 + result.at("path").size());
  CHECK(lines[0] == "x,y,z");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    double x = 0, y = 0, z = 0;
    REQUIRE(std::sscanf(lines[i].c_str(), "%lf,%lf,%lf", &x, &y, &z) == 3);
    const json& p = result.at("path")[i - 1];
    CHECK(x == p[0].get<double>());  // written with 17 digits: exactly the same doubles
    CHECK(y == p[1].get<double>());
    CHECK(z == p[2].get<double>());
  }
  const std::string svg = read_text(dir.file("p.svg"));
  CHECK(renders(dir, svg, "plan"));
  CHECK(contains(svg, "altitude profile"));
  CHECK(contains(svg, "convergence"));
  CHECK_FALSE(contains(svg, "nan"));
  // The CSV is a path file `eval` reads, and it scores the same.
  const Run e = run_sprout(dir, "eval paper --path " + in(dir, "p.csv"));
  check_clean(e);
  REQUIRE(e.code == 0);
  CHECK(parse_json(e.out).at("cost").at("total").get<double>() ==
        doctest::Approx(result.at("cost").at("total").get<double>()).epsilon(1e-12));
}

TEST_CASE("cli outputs: a geo-referenced plan gives missions whose legs were checked exactly") {
  TempDir dir;
  const Run r = run_sprout(dir, "plan " + geo_example() + " --iterations 30 --out " +
                                    in(dir, "r.json") + " --plan " + in(dir, "m.plan") + " --wpl " +
                                    in(dir, "m.txt") + " --geojson " + in(dir, "m.geojson"));
  check_clean(r);
  REQUIRE(r.code == 0);
  CHECK(contains(r.err, "mission: "));
  CHECK(contains(r.err, "checked exactly: feasible"));
  const json result = parse_json(read_text(dir.file("r.json")));
  const json& mission = result.at("mission");
  const std::size_t n = mission.at("mission_waypoints");
  CHECK(n >= 2);
  CHECK(n < result.at("path").size());  // 2 m of tolerance drops most of the 100 samples
  CHECK(mission.at("feasible") == true);
  CHECK(mission.at("min_threat_clearance").get<double>() >= 0);
  CHECK(mission.at("min_terrain_clearance").get<double>() >= 10);  // R_u

  const json plan = parse_json(read_text(dir.file("m.plan")));
  CHECK(plan.at("mission").at("items").size() == n);  // take-off to the start, then n - 1
  CHECK(plan.at("mission").at("items")[0].at("frame") == 3);
  const auto wpl = lines_of(read_text(dir.file("m.txt")));
  CHECK(wpl.size() == n + 2);  // header and home
  const json geojson = parse_json(read_text(dir.file("m.geojson")));
  const json& line = geojson.at("features")[0].at("geometry");
  CHECK(line.at("type") == "LineString");
  REQUIRE(line.at("coordinates").size() == n);
  // paper-geo's origin is (-10.509, 105.6096); the start is 100 m east and 100 m north of it.
  const json& first = line.at("coordinates")[0];
  CHECK(first[0].get<double>() == doctest::Approx(105.6096 + 100 / 109440.0).epsilon(1e-7));
  CHECK(first[1].get<double>() == doctest::Approx(-10.509 + 100 / 110574.0).epsilon(1e-6));
  CHECK(first[2].get<double>() == doctest::Approx(300).epsilon(1e-4));
  const json& last = line.at("coordinates")[n - 1];
  CHECK(last[2].get<double>() == doctest::Approx(250).epsilon(1e-3));
}

TEST_CASE("cli outputs: --altitude-frame amsl and --thin 0") {
  TempDir dir;
  const Run r = run_sprout(dir, "plan " + geo_example() +
                                    " --iterations 20 --refine none --thin 0 --altitude-frame "
                                    "amsl --out " +
                                    in(dir, "r.json") + " --plan " + in(dir, "m.plan"));
  check_clean(r);
  REQUIRE(r.code == 0);
  const json result = parse_json(read_text(dir.file("r.json")));
  const json plan = parse_json(read_text(dir.file("m.plan")));
  const json& items = plan.at("mission").at("items");
  CHECK(result.at("mission").at("altitude_frame") == "amsl");
  CHECK(items[0].at("frame") == 0);
  // Tolerance 0 drops only points exactly on a leg: a curved path keeps (nearly) all of them.
  CHECK(items.size() + 5 >= result.at("path").size());
  // AMSL: the origin is at sea level, so the take-off altitude is the start's z.
  CHECK(items[0].at("params")[6].get<double>() == doctest::Approx(300).epsilon(1e-4));
}

TEST_CASE("cli outputs: what cannot be exported is refused before any work, with no file") {
  TempDir dir;
  const std::string out = " --out " + in(dir, "r.json");
  check_bad_input(run_sprout(dir, "plan --plan " + in(dir, "m.plan") + out), {"geo", "required"});
  check_no_output_file(dir, "m.plan");
  check_no_output_file(dir, "r.json");
  check_bad_input(run_sprout(dir, "plan " + geo_example() + " --altitude-frame agl --plan " +
                                      in(dir, "m.plan") + out),
                  {"--altitude-frame", "agl"});
  check_bad_input(
      run_sprout(dir, "plan " + geo_example() + " --thin -1 --plan " + in(dir, "m.plan") + out),
      {"--thin"});
  check_bad_input(run_sprout(dir, "plan --csv " + in(dir, "nowhere/p.csv") + out),
                  {"--csv", "does not exist"});
  check_bad_input(
      run_sprout(dir, "plan --csv " + in(dir, "same") + " --svg " + in(dir, "same") + out),
      {"--svg", "also named"});
  check_bad_input(
      run_sprout(dir, "eval " + geo_example() + " --straight --plan " + in(dir, "m.plan") + out),
      {"--straight", "not feasible"});
  for (const char* name : {"m.plan", "r.json", "same", "p.csv"}) check_no_output_file(dir, name);
}

TEST_CASE("cli outputs: no feasible path writes the result and the figure, not the missions") {
  TempDir dir;
  // The paper scenario placed on the Earth, with the target walled in by threats.
  json walled = parse_json(read_text(SPROUT_SOURCE_DIR "/examples/scenarios/paper-geo.json"));
  walled["threats"] = walled_in_threats();
  const auto scenario = dir.write("walled.json", walled.dump());
  const Run r = run_sprout(dir, "plan " + quoted(scenario.string()) + " --iterations 5 --out " +
                                    in(dir, "r.json") + " --svg " + in(dir, "f.svg") + " --plan " +
                                    in(dir, "m.plan") + " --csv " + in(dir, "p.csv"));
  check_clean(r);
  CHECK(r.code == 1);
  CHECK(contains(r.err, "were not written"));
  CHECK(parse_json(read_text(dir.file("r.json"))).at("status") == "no feasible path");
  CHECK(renders(dir, read_text(dir.file("f.svg")), "walled"));
  check_no_output_file(dir, "m.plan");
  check_no_output_file(dir, "p.csv");
}

TEST_CASE("cli outputs: eval exports a given path, and writes to a pipe in place") {
  TempDir dir;
  Run r = run_sprout(dir, "plan " + geo_example() + " --iterations 20 --refine none -q --out " +
                              in(dir, "r.json"));
  REQUIRE(r.code == 0);
  r = run_sprout(dir, "eval " + geo_example() + " --path " + in(dir, "r.json") + " --geojson " +
                          in(dir, "g.json") + " --svg " + in(dir, "e.svg") + " --out " +
                          in(dir, "e.json"));
  check_clean(r);
  REQUIRE(r.code == 0);
  CHECK(parse_json(read_text(dir.file("e.json"))).at("mission").at("feasible") == true);
  CHECK(renders(dir, read_text(dir.file("e.svg")), "eval"));
  // A FIFO is written in place (renaming a temporary file over it would replace the pipe).
  const auto fifo = dir.file("pipe");
  REQUIRE(std::system(("mkfifo " + quoted(fifo.string())).c_str()) == 0);
  const std::string reader = "cat " + quoted(fifo.string()) + " > " + in(dir, "from-pipe.json");
  r = run_sprout(
      dir, "eval paper --straight --out " + quoted(fifo.string()) + " & " + reader + "; wait");
  CHECK(std::filesystem::is_fifo(fifo));
  CHECK(parse_json(read_text(dir.file("from-pipe.json"))).at("waypoints") == 100);
}

TEST_CASE("cli outputs: --min-clearance keeps the mission legs above the ground, or refuses") {
  TempDir dir;
  const std::string planned = in(dir, "planned.json");
  REQUIRE(run_sprout(dir,
                     "plan " + geo_example() + " --iterations 20 --refine none -q --out " + planned)
              .code == 0);
  const std::string eval = "eval " + geo_example() + " --path " + planned;
  // Without it: the lowest leg is reported, and nothing is put back for it.
  const Run plain =
      run_sprout(dir, eval + " --plan " + in(dir, "a.plan") + " --out " + in(dir, "a.json"));
  check_clean(plain);
  REQUIRE(plain.code == 0);
  CHECK(contains(plain.err, "lowest leg "));
  CHECK_FALSE(contains(plain.err, "--min-clearance"));
  const json a = parse_json(read_text(dir.file("a.json"))).at("mission");
  CHECK(a.at("min_clearance").is_null());
  CHECK(a.at("restored_for_clearance") == 0);
  const double lowest = a.at("min_leg_clearance");
  CHECK(lowest >= 10);  // the plan's own rule: R_u above the terrain
  // The whole path's legs (a thinned leg may fly higher, where it skips a dip of the path).
  REQUIRE(run_sprout(dir,
                     eval + " --thin 0 --plan " + in(dir, "f.plan") + " --out " + in(dir, "f.json"))
              .code == 0);
  const double dense =
      parse_json(read_text(dir.file("f.json"))).at("mission").at("min_leg_clearance");
  CHECK(dense >= 10);

  // Between the two, when there is room: waypoints come back and every leg keeps it.
  if (dense > lowest + 0.2) {
    const double asked = 0.5 * (lowest + dense);
    const Run kept =
        run_sprout(dir, eval + " --min-clearance " + std::to_string(asked) + " --plan " +
                            in(dir, "k.plan") + " --out " + in(dir, "k.json"));
    check_clean(kept);
    REQUIRE(kept.code == 0);
    CHECK(contains(kept.err, "for --min-clearance"));
    const json k = parse_json(read_text(dir.file("k.json"))).at("mission");
    CHECK(k.at("min_leg_clearance").get<double>() >= asked);
    CHECK(k.at("restored_for_clearance").get<int>() >= 1);
    CHECK(k.at("mission_waypoints").get<int>() > a.at("mission_waypoints").get<int>());
  }
  // What the whole path cannot keep is refused: one line naming the option, the worst leg and its
  // clearance; no file at all.
  const Run refused = run_sprout(
      dir, "plan " + geo_example() + " --iterations 20 --refine none --min-clearance " +
               std::to_string(std::max(dense, lowest) + 5) + " --plan " + in(dir, "r.plan") +
               " --wpl " + in(dir, "r.waypoints") + " --out " + in(dir, "r.json"));
  check_bad_input(refused, {"--min-clearance", "worst leg", "waypoint", "above it at"});
  for (const char* name : {"r.plan", "r.waypoints", "r.json"}) check_no_output_file(dir, name);
  // Bad values, and the option without a mission file, are refused before any work.
  for (const char* value : {"-1", "nan", "inf", "20000"}) {
    CAPTURE(value);
    check_bad_input(
        run_sprout(dir, eval + " --min-clearance " + value + " --plan " + in(dir, "b.plan")),
        {"--min-clearance", "between 0 and 10000"});
  }
  check_bad_input(run_sprout(dir, eval + " --min-clearance 5"),
                  {"--min-clearance", "--plan, --wpl or --geojson"});
  check_no_output_file(dir, "b.plan");
}
