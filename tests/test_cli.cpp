// The `sprout` command line, run as a real process: exit codes, stdout/stderr, --out files.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace {

using nlohmann::json;
using namespace sprout::test;

constexpr double kPi = 3.14159265358979323846;

// The paper scenario's inputs (cost-model §1, Table 1).
const double kStart[3] = {100, 100, 300};
const double kTarget[3] = {850, 750, 250};
struct Table1Row {
  double x, y, z, radius;
};
const Table1Row kTable1[4] = {
    {400, 450, 300, 20}, {480, 370, 300, 20}, {560, 290, 300, 30}, {300, 300, 300, 30}};
constexpr double kSpeed = 20, kSafeRadius = 10;

double hard_radius(double r_o) {
  const double ratio = std::fabs(r_o - kSafeRadius) / (r_o + kSafeRadius);
  return std::max(r_o + 2 * kSpeed * ratio, r_o + kSafeRadius);
}
double danger_radius(double r_o) {
  const double ratio = std::fabs(r_o - kSafeRadius) / (r_o + kSafeRadius);
  return std::max(3 * (r_o + kSpeed * ratio), hard_radius(r_o));
}

double distance(const double (&a)[3], const double (&b)[3]) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

// Distance from (x, y, z) to the straight start-target segment.
double distance_to_segment(double x, double y, double z) {
  double d[3], v[3];
  for (int i = 0; i < 3; ++i) d[i] = kTarget[i] - kStart[i];
  v[0] = x - kStart[0];
  v[1] = y - kStart[1];
  v[2] = z - kStart[2];
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double t = std::clamp((v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) / dd, 0.0, 1.0);
  double e = 0;
  for (int i = 0; i < 3; ++i) e += (v[i] - t * d[i]) * (v[i] - t * d[i]);
  return std::sqrt(e);
}

// Z2 and Z4 of a straight start-target line of n waypoints (cost-model §4): no turns, the same
// pitch on every segment.
double straight_altitude_cost() {
  return 0.5 * std::fabs(kTarget[2] - kStart[2]);
}
double straight_pitch_rad() {
  return std::atan2(std::fabs(kTarget[2] - kStart[2]),
                    std::hypot(kTarget[0] - kStart[0], kTarget[1] - kStart[1]));
}
double straight_maneuver_cost(std::size_t n) {
  return static_cast<double>(n - 1) * 0.4 * straight_pitch_rad() / (45 * kPi / 180);
}

// A straight start-target CSV of n points, header included.
std::string straight_csv(std::size_t n) {
  std::string text = "x,y,z\n";
  char buffer[128];
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    double p[3];
    for (int a = 0; a < 3; ++a) p[a] = kStart[a] + t * (kTarget[a] - kStart[a]);
    if (i + 1 == n) std::copy(kTarget, kTarget + 3, p);
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g\n", p[0], p[1], p[2]);
    text += buffer;
  }
  return text;
}

double straight_length() {
  return distance(kStart, kTarget);
}

// The checks on an `eval` report of the straight paper line of n waypoints.
void check_straight_paper_report(const json& report, std::size_t n) {
  CAPTURE(report.dump(2));
  CHECK(report.at("scenario") == "paper");
  CHECK(report.at("waypoints") == n);
  CHECK(report.at("feasible") == false);
  const auto& cost = report.at("cost");
  CHECK(cost.at("total").is_null());
  CHECK(cost.at("length").get<double>() == doctest::Approx(straight_length()).epsilon(1e-9));
  CHECK(cost.at("altitude").get<double>() ==
        doctest::Approx(straight_altitude_cost()).epsilon(1e-9));
  // Loose here: see "cli: a straight line has no yaw" for the 1e-9 check.
  CHECK(cost.at("maneuver").get<double>() ==
        doctest::Approx(straight_maneuver_cost(n)).epsilon(1e-5));
  CHECK(cost.at("threat").is_number());
  CHECK(cost.at("threat").get<double>() > 0);

  // The threats the line certainly crosses (by more than 1 m) and certainly misses.
  std::set<std::size_t> hit, clear;
  double min_clearance = 1e300;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& t = kTable1[i];
    const double gap = distance_to_segment(t.x, t.y, t.z) - hard_radius(t.radius);
    min_clearance = std::min(min_clearance, gap);
    if (gap < -1) hit.insert(i);
    if (gap > 1) clear.insert(i);
  }
  REQUIRE_FALSE(hit.empty());
  std::set<std::size_t> reported;
  for (const auto& reason : report.at("infeasible")) {
    CHECK(reason.contains("message"));
    if (reason.at("reason") == "threat_collision")
      reported.insert(reason.at("threat").get<std::size_t>());
  }
  for (auto i : hit) CHECK(reported.count(i) == 1);
  for (auto i : clear) CHECK(reported.count(i) == 0);

  const auto& safety = report.at("safety");
  for (const char* key : {"min_threat_clearance", "min_terrain_clearance", "max_yaw_deg",
                          "max_pitch_deg", "within_maneuver_limits"}) {
    CAPTURE(key);
    CHECK(safety.contains(key));
  }
  // Check nodes 1 m apart find the closest approach to within a few centimetres.
  CHECK(std::fabs(safety.at("min_threat_clearance").get<double>() - min_clearance) < 0.1);
  CHECK(std::fabs(safety.at("max_yaw_deg").get<double>()) < 1e-4);
  CHECK(safety.at("max_pitch_deg").get<double>() ==
        doctest::Approx(straight_pitch_rad() * 180 / kPi).epsilon(1e-9));
  CHECK(safety.at("within_maneuver_limits") == true);
  CHECK(safety.at("min_terrain_clearance").is_number());  // the paper scenario has terrain
}

std::string fixed3(double x) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << x;
  return s.str();
}

}  // namespace

TEST_CASE("cli: validate with no argument checks the built-in paper scenario") {
  TempDir dir;
  const Run r = run_sprout(dir, "validate");
  check_clean(r);
  CAPTURE(r.out);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "'paper' is valid"));
  for (const auto& t : kTable1) {
    CHECK(contains(r.out, fixed3(hard_radius(t.radius))));
    CHECK(contains(r.out, fixed3(danger_radius(t.radius))));
  }
  CHECK(contains(r.out, "33.333"));  // cost-model §2's own figures
  CHECK(contains(r.out, "120.000"));
  CHECK(r.err.empty());
}

TEST_CASE("cli: validate paper --json gives the threat radii") {
  TempDir dir;
  const Run r = run_sprout(dir, "validate paper --json");
  check_clean(r);
  CHECK(r.code == 0);
  const json j = parse_json(r.out);
  CHECK(j.at("valid") == true);
  CHECK(j.at("scenario").at("name") == "paper");
  const auto& radii = j.at("threat_radii");
  REQUIRE(radii.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(radii[i].at("obstacle_radius").get<double>() == kTable1[i].radius);
    CHECK(radii[i].at("hard_radius").get<double>() ==
          doctest::Approx(hard_radius(kTable1[i].radius)).epsilon(1e-12));
    CHECK(radii[i].at("danger_radius").get<double>() ==
          doctest::Approx(danger_radius(kTable1[i].radius)).epsilon(1e-12));
  }
}

TEST_CASE("cli: eval paper --straight reports an infeasible line and its costs") {
  TempDir dir;
  const Run r = run_sprout(dir, "eval paper --straight");
  check_clean(r);
  CHECK(r.code == 0);
  // One summary line on stderr, as plan gives (none with --quiet).
  CHECK(lines_of(r.err).size() == 1);
  CHECK(contains(r.err, "eval on 'paper' (100 waypoints): not feasible"));
  CHECK(run_sprout(dir, "eval paper --straight -q").err.empty());
  CHECK(straight_length() == doctest::Approx(993.73).epsilon(1e-5));
  check_straight_paper_report(parse_json(r.out), 100);  // evaluation.samples
}

// Z4 of a straight line is exactly the pitch term: every yaw angle is 0. arccos of a cosine that
// rounds to 1 - 1 ulp is 1.5e-8 rad, so an arccos-based yaw adds about 1e-6 to Z4 (7e-8 relative),
// beyond the 1e-9 to which cost-model.md says an independent implementation must reproduce Z1..Z4.
TEST_CASE("cli: a straight line has no yaw (Z4 to 1e-9 relative)") {
  TempDir dir;
  const auto csv = dir.write("line.csv", straight_csv(50));
  for (const std::string& args :
       {std::string("eval paper --straight"), "eval paper --path " + quoted(csv.string())}) {
    CAPTURE(args);
    const Run r = run_sprout(dir, args);
    check_clean(r);
    REQUIRE(r.code == 0);
    const json report = parse_json(r.out);
    const std::size_t n = report.at("waypoints").get<std::size_t>();
    CHECK(report.at("cost").at("maneuver").get<double>() ==
          doctest::Approx(straight_maneuver_cost(n)).epsilon(1e-9));
    CHECK(std::fabs(report.at("safety").at("max_yaw_deg").get<double>()) < 1e-9);
  }
}

TEST_CASE("cli: eval paper --path CSV gives the same length") {
  TempDir dir;
  const auto csv = dir.write("line.csv", straight_csv(50));
  const Run r = run_sprout(dir, "eval paper --path " + quoted(csv.string()));
  check_clean(r);
  CHECK(r.code == 0);
  check_straight_paper_report(parse_json(r.out), 50);
}

TEST_CASE("cli: eval --out writes the file and nothing on stdout, the summary on stderr") {
  TempDir dir;
  const auto out = dir.file("report.json");
  const Run r = run_sprout(dir, "eval paper --straight --out " + quoted(out.string()));
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(r.out.empty());
  CHECK(lines_of(r.err).size() == 1);
  CHECK(contains(r.err, "not feasible"));
  REQUIRE(std::filesystem::exists(out));
  check_straight_paper_report(parse_json(read_text(out)), 100);
  // No temporary sibling left.
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);
  }
}

TEST_CASE("cli: bad inputs exit 2 with one error line naming the field") {
  TempDir dir;
  const std::string out = " --out " + quoted(dir.file("out.json").string());

  SUBCASE("malformed scenario JSON") {
    const auto file = dir.write("broken.json", "{\"uav\": {\"speed\": 20,\n");
    check_bad_input(run_sprout(dir, "eval " + quoted(file.string()) + " --straight" + out),
                    {"scenario", "broken.json", "not valid JSON"});
  }
  SUBCASE("an unknown field") {
    const auto file = dir.write("unknown.json", R"({"uav": {"sped": 20}})");
    check_bad_input(run_sprout(dir, "eval " + quoted(file.string()) + " --straight" + out),
                    {"uav.sped", "speed"});
  }
  SUBCASE("an unknown top-level field, through validate") {
    const auto file = dir.write("top.json", R"({"foo": 1})");
    check_bad_input(run_sprout(dir, "validate " + quoted(file.string())), {"foo", "unknown"});
  }
  SUBCASE("an invalid value") {
    const auto file = dir.write("speed.json", R"({"uav": {"speed": -1}})");
    check_bad_input(run_sprout(dir, "eval " + quoted(file.string()) + " --straight" + out),
                    {"uav.speed", "positive"});
  }
  SUBCASE("an overflowing number in the scenario (1e999)") {
    const auto file = dir.write("overflow.json", R"({"uav": {"speed": 1e999}})");
    check_bad_input(run_sprout(dir, "eval " + quoted(file.string()) + " --straight" + out), {});
  }
  SUBCASE("an overflowing number in a JSON path (1e999)") {
    const auto file = dir.write(
        "overflow-path.json", R"({"path": [[100, 100, 300], [500, 500, 1e999], [850, 750, 250]]})");
    check_bad_input(run_sprout(dir, "eval paper --path " + quoted(file.string()) + out), {"path"});
  }
  SUBCASE("an unknown scenario name") {
    check_bad_input(run_sprout(dir, "eval nonesuch --straight" + out), {"scenario", "nonesuch"});
  }
  SUBCASE("a path with the wrong endpoints") {
    std::string text = straight_csv(10);
    const auto first_newline = text.find('\n');
    const auto second_newline = text.find('\n', first_newline + 1);
    text.replace(first_newline + 1, second_newline - first_newline - 1, "0,0,300");
    const auto csv = dir.write("wrong.csv", text);
    check_bad_input(run_sprout(dir, "eval paper --path " + quoted(csv.string()) + out),
                    {"path", "first point"});
  }
  SUBCASE("a missing path file") {
    const auto csv = dir.file("missing.csv");
    check_bad_input(run_sprout(dir, "eval paper --path " + quoted(csv.string()) + out),
                    {"path", "missing.csv"});
  }
  SUBCASE("a path file with a non-number") {
    const auto csv = dir.write("nan.csv", "100,100,300\nnan,5,5\n850,750,250\n");
    check_bad_input(run_sprout(dir, "eval paper --path " + quoted(csv.string()) + out),
                    {"path", "line 2"});
  }
  SUBCASE("both --path and --straight") {
    const auto csv = dir.write("line.csv", straight_csv(5));
    check_bad_input(run_sprout(dir, "eval paper --straight --path " + quoted(csv.string()) + out),
                    {"--path"});
  }
  SUBCASE("neither --path nor --straight") {
    check_bad_input(run_sprout(dir, "eval paper" + out), {"--path", "--straight"});
  }
  check_no_output_file(dir, "out.json");
}

TEST_CASE("cli: unknown subcommands and options exit 2") {
  TempDir dir;
  for (const char* args : {"frobnicate", "eval paper --straight --bogus", "validate --frob",
                           "--bogus", "", "eval paper --samples", "--bogus validate paper"}) {
    CAPTURE(args);
    const Run r = run_sprout(dir, args);
    check_clean(r);
    CHECK(r.code == 2);
    CHECK_FALSE(r.err.empty());
    CHECK(contains(r.err, "sprout"));
  }
  // The message names the stray word and the commands there are.
  const Run r = run_sprout(dir, "frobnicate");
  CHECK(contains(r.err, "'frobnicate'"));
  CHECK(contains(r.err, "validate, eval"));
  // A stray word before a command is refused, not ignored.
  CHECK(run_sprout(dir, "--bogus validate paper").out.empty());
}

TEST_CASE("cli: --help and --version exit 0") {
  TempDir dir;
  Run r = run_sprout(dir, "--help");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "validate"));
  CHECK(contains(r.out, "eval"));
  r = run_sprout(dir, "eval --help");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "--straight"));
  CHECK(contains(r.out, "--path"));
  CHECK(contains(r.out, "--out"));
  r = run_sprout(dir, "validate --help");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "--json"));
  r = run_sprout(dir, "--version");
  check_clean(r);
  CHECK(r.code == 0);
  CHECK(contains(r.out, "sprout"));
}
