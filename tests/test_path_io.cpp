// Path files for `sprout eval`: CSV and JSON, their errors, the endpoint check, the straight line.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "input_error_checks.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/io/scenario_io.hpp"

namespace {

using sprout::InputError;
using sprout::Vec3;
using sprout::Waypoints;
using sprout::test::contains;

const Waypoints kThree = {Vec3(1, 2, 3), Vec3(4.5, -5, 6e2), Vec3(7, 8, 9)};

void check_three(const Waypoints& path) {
  REQUIRE(path.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(path[i].x() == kThree[i].x());
    CHECK(path[i].y() == kThree[i].y());
    CHECK(path[i].z() == kThree[i].z());
  }
}

// read_path_file must throw an InputError with this field whose message holds every word.
void check_refused(const std::filesystem::path& file, const std::string& field,
                   const std::vector<std::string>& words) {
  sprout::test::check_input_error([&] { sprout::read_path_file(file); }, field, words);
}

sprout::Scenario default_scenario() {
  return sprout::parse_scenario(nlohmann::json::object(), ".");
}

}  // namespace

TEST_CASE("path_io: CSV with and without the header") {
  sprout::test::TempDir dir;
  check_three(sprout::read_path_file(dir.write("a.csv", "x,y,z\n1,2,3\n4.5,-5,6e2\n7,8,9\n")));
  check_three(sprout::read_path_file(dir.write("b.csv", "1,2,3\n4.5,-5,6e2\n7,8,9\n")));
  // No newline at the end, spaces around cells and the header's names.
  check_three(
      sprout::read_path_file(dir.write("c.csv", " x , y , z \n 1 , 2 , 3\n4.5,-5,6e2\n7,8,9")));
}

TEST_CASE("path_io: CSV comments and blank lines and CRLF line endings") {
  sprout::test::TempDir dir;
  check_three(sprout::read_path_file(
      dir.write("a.csv", "# a path\n\nx,y,z\n# first\n1,2,3\n\n   \n4.5,-5,6e2\n#\n7,8,9\n\n")));
  check_three(
      sprout::read_path_file(dir.write("b.csv", "x,y,z\r\n1,2,3\r\n4.5,-5,6e2\r\n7,8,9\r\n")));
  check_three(
      sprout::read_path_file(dir.write("c.csv", "# c\r\n\r\n1,2,3\r\n4.5,-5,6e2\r\n7,8,9")));
}

TEST_CASE("path_io: result JSON and a bare JSON array") {
  sprout::test::TempDir dir;
  check_three(sprout::read_path_file(dir.write(
      "a.json", R"({"feasible": true, "path": [[1, 2, 3], [4.5, -5, 6e2], [7, 8, 9]]})")));
  check_three(sprout::read_path_file(dir.write("b.json", "[[1,2,3],[4.5,-5,600],[7,8,9]]")));
  check_three(
      sprout::read_path_file(dir.write("c.json", "\n  [[1,2,3],\r\n[4.5,-5,600],[7,8,9]]\n")));
}

TEST_CASE("path_io: a missing file and too few points name the path") {
  sprout::test::TempDir dir;
  const auto missing = dir.file("nope.csv");
  check_refused(missing, "path", {"does not exist", missing.string()});
  check_refused(dir.write("one.csv", "x,y,z\n1,2,3\n"), "path", {"at least 2 points", "got 1"});
  check_refused(dir.write("empty.csv", ""), "path", {"at least 2 points", "got 0"});
  check_refused(dir.write("header.csv", "x,y,z\n# nothing\n"), "path", {"at least 2 points"});
  check_refused(dir.write("one.json", R"({"path": [[1, 2, 3]]})"), "path", {"at least 2 points"});
  check_refused(dir.write("none.json", "[]"), "path", {"at least 2 points"});
}

TEST_CASE("path_io: CSV with the wrong column count names the line") {
  sprout::test::TempDir dir;
  const auto two = dir.write("two.csv", "x,y,z\n1,2,3\n4,5\n7,8,9\n");
  check_refused(two, "path", {"line 3", "3 columns", "got 2", two.string()});
  check_refused(dir.write("four.csv", "1,2,3\n4,5,6,7\n"), "path", {"line 2", "got 4"});
  check_refused(dir.write("one.csv", "1,2,3\n4 5 6\n"), "path", {"line 2", "got 1"});
  // The separator is the first row's: a comma row after semicolon ones is one cell.
  check_refused(dir.write("semi.csv", "1;2;3\n4,5,6\n"), "path", {"line 2", "3 columns", "got 1"});
}

TEST_CASE("path_io: CSV cells that are not finite numbers are refused") {
  sprout::test::TempDir dir;
  check_refused(dir.write("a.csv", "1,2,3\n4,abc,6\n"), "path",
                {"line 2", "'abc'", "not a finite number"});
  check_refused(dir.write("b.csv", "1,2,3\n4,5,6m\n"), "path", {"line 2", "'6m'"});
  check_refused(dir.write("c.csv", "1,2,3\n4,,6\n"), "path", {"line 2", "not a finite number"});
  check_refused(dir.write("nan.csv", "1,2,3\nnan,5,6\n"), "path", {"'nan'", "not a finite"});
  check_refused(dir.write("NaN.csv", "1,2,3\n4,NaN,6\n"), "path", {"'NaN'"});
  check_refused(dir.write("inf.csv", "1,2,3\n4,5,inf\n"), "path", {"'inf'", "not a finite"});
  check_refused(dir.write("minf.csv", "1,2,3\n4,5,-Infinity\n"), "path", {"'-Infinity'"});
  check_refused(dir.write("huge.csv", "1,2,3\n4,5,1e999\n"), "path", {"'1e999'"});
  // A header is only a header on the first row.
  check_refused(dir.write("late.csv", "1,2,3\nx,y,z\n4,5,6\n"), "path", {"line 2", "'x'"});
}

// Two edge cases of read_csv (path_io.cpp): std::getline drops an empty last cell, so "1,2,3,"
// (four columns, the last empty) passes as three while "1,2,3,," is refused as four; and
// std::stod throws out_of_range on a subnormal such as 1e-320, so a finite number is reported as
// "not a finite number".
TEST_CASE("path_io: CSV trailing empty cells and subnormal numbers") {
  sprout::test::TempDir dir;
  check_refused(dir.write("trailing.csv", "1,2,3,\n4,5,6,\n"), "path", {"line 1", "got 4"});
  const Waypoints tiny = [&] {
    try {
      return sprout::read_path_file(dir.write("tiny.csv", "1,2,3\n4,5,1e-320\n"));
    } catch (const InputError& e) {
      FAIL_CHECK("a subnormal coordinate was refused: " << std::string(e.what()));
      return Waypoints{};
    }
  }();
  if (tiny.size() == 2) CHECK(tiny[1].z() == 1e-320);
}

TEST_CASE("path_io: malformed or mis-shaped JSON is refused") {
  sprout::test::TempDir dir;
  const auto broken = dir.write("broken.json", R"({"path": [[1, 2, 3], [4, 5)");
  check_refused(broken, "path", {"not valid JSON", broken.string()});
  check_refused(dir.write("nopath.json", R"({"points": [[1, 2, 3], [4, 5, 6]]})"), "path",
                {"\"path\" array"});
  check_refused(dir.write("notarray.json", R"({"path": 5})"), "path", {"\"path\" array"});
  check_refused(dir.write("short.json", R"({"path": [[1, 2, 3], [4, 5]]})"), "path[1]",
                {"[x, y, z]"});
  check_refused(dir.write("long.json", R"({"path": [[1, 2, 3, 4], [4, 5, 6]]})"), "path[0]",
                {"[x, y, z]"});
  check_refused(dir.write("string.json", R"([[1, 2, 3], [4, "5", 6], [7, 8, 9]])"), "path[1]",
                {"finite numbers"});
  check_refused(dir.write("null.json", R"([[1, 2, 3], [4, 5, 6], [7, null, 9]])"), "path[2]",
                {"finite numbers"});
  check_refused(dir.write("scalar.json", R"([[1, 2, 3], 7])"), "path[1]", {"[x, y, z]"});
}

TEST_CASE("path_io: an overflowing number in a JSON path is an InputError") {
  // nlohmann 3.11 refuses 1e999 while parsing with json::out_of_range (406), which is not a
  // json::parse_error; either way the user must get an InputError naming the path.
  sprout::test::TempDir dir;
  const auto file = dir.write("overflow.json", R"({"path": [[1, 2, 3], [4, 5, 1e999]]})");
  try {
    sprout::read_path_file(file);
    FAIL_CHECK("1e999 was accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK((e.field() == "path" || e.field() == "path[1]"));
  } catch (const std::exception& e) {
    FAIL_CHECK(
        "1e999 in a path file escaped as a non-InputError (CLI exit 3): " << std::string(e.what()));
  }
}

TEST_CASE("path_io: require_endpoints checks the first and the last point") {
  const auto s = default_scenario();
  const Vec3 middle = 0.5 * (s.start + s.target) + Vec3(0, 0, 20);
  CHECK_NOTHROW(sprout::require_endpoints(s, {s.start, s.target}));
  CHECK_NOTHROW(sprout::require_endpoints(s, {s.start, middle, s.target}));
  // Within the tolerance (1e-6 of the box's largest side, here about 1 mm).
  CHECK_NOTHROW(
      sprout::require_endpoints(s, {s.start + Vec3(1e-4, -1e-4, 1e-4), middle, s.target}));

  auto refused = [&](const Waypoints& path, const std::string& word) {
    try {
      sprout::require_endpoints(s, path);
      FAIL_CHECK("accepted wrong endpoints");
    } catch (const InputError& e) {
      CHECK(e.field() == "path");
      const std::string what = e.what();
      CAPTURE(what);
      CHECK(contains(what, word));
    }
  };
  refused({s.start + Vec3(1, 0, 0), middle, s.target}, "first point");
  refused({s.start, middle, s.target + Vec3(0, 0, -1)}, "last point");
  refused({s.target, middle, s.start}, "first point");
  refused({s.start, middle}, "last point");
  refused({s.start + Vec3(0, 0.01, 0), s.target}, "start");
}

TEST_CASE("path_io: straight_path has the count and exact ends and equal spacing") {
  const auto s = default_scenario();
  for (std::size_t count : {2u, 3u, 50u, 100u, 257u}) {
    CAPTURE(count);
    const Waypoints path = sprout::straight_path(s, count);
    REQUIRE(path.size() == count);
    CHECK(path.front() == s.start);
    CHECK(path.back() == s.target);
    const double step = (s.target - s.start).norm() / static_cast<double>(count - 1);
    const Vec3 direction = (s.target - s.start).normalized();
    for (std::size_t i = 0; i + 1 < count; ++i) {
      CAPTURE(i);
      const Vec3 d = path[i + 1] - path[i];
      CHECK(d.norm() == doctest::Approx(step).epsilon(1e-9));
      CHECK(d.normalized().dot(direction) == doctest::Approx(1).epsilon(1e-12));
    }
    CHECK_NOTHROW(sprout::require_endpoints(s, path));
  }
}

TEST_CASE("path_io: a path written as CSV reads back") {
  sprout::test::TempDir dir;
  const auto s = default_scenario();
  const Waypoints line = sprout::straight_path(s, 50);
  std::string text = "x,y,z\n";
  char buffer[128];
  for (const auto& p : line) {
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g\n", p.x(), p.y(), p.z());
    text += buffer;
  }
  const Waypoints back = sprout::read_path_file(dir.write("line.csv", text));
  REQUIRE(back.size() == line.size());
  for (std::size_t i = 0; i < line.size(); ++i) CHECK(back[i] == line[i]);
  CHECK_NOTHROW(sprout::require_endpoints(s, back));
}

TEST_CASE("path_io: a CSV header names x, y and z in any order and case, other columns ignored") {
  sprout::test::TempDir dir;
  check_three(sprout::read_path_file(dir.write("zxy.csv", "z,x,y\n3,1,2\n6e2,4.5,-5\n9,7,8\n")));
  check_three(sprout::read_path_file(dir.write("XYZ.csv", "X,Y,Z\n1,2,3\n4.5,-5,6e2\n7,8,9\n")));
  check_three(sprout::read_path_file(
      dir.write("quoted.csv", "\"y\",\"X\",\"z\"\n2,1,3\n-5,4.5,600\n8,7,9\n")));
  std::vector<std::string> notes;
  check_three(sprout::read_path_file(
      dir.write("t.csv", "t,x,y,z,speed\n0,1,2,3,5\n1,4.5,-5,6e2,5\n2,7,8,9,5\n"), &notes));
  REQUIRE(notes.size() == 1);
  CHECK(contains(notes[0], "'t' (column 1)"));
  CHECK(contains(notes[0], "'speed' (column 5)"));
  CHECK(contains(notes[0], "ignored"));
  notes.clear();
  check_three(sprout::read_path_file(dir.write("plain.csv", "1,2,3\n4.5,-5,6e2\n7,8,9\n"), &notes));
  CHECK(notes.empty());
}

TEST_CASE("path_io: CSV with a byte-order mark, tabs or semicolons") {
  sprout::test::TempDir dir;
  check_three(sprout::read_path_file(dir.write("bom.csv",
                                               "\xEF\xBB\xBF"
                                               "x,y,z\n1,2,3\n4.5,-5,6e2\n7,8,9\n")));
  check_three(sprout::read_path_file(dir.write("bom-bare.csv",
                                               "\xEF\xBB\xBF"
                                               "1,2,3\n4.5,-5,6e2\n7,8,9")));
  check_three(sprout::read_path_file(dir.write("bom.json",
                                               "\xEF\xBB\xBF"
                                               "[[1,2,3],[4.5,-5,600],[7,8,9]]")));
  check_three(
      sprout::read_path_file(dir.write("tab.tsv", "x\ty\tz\n1\t2\t3\n4.5\t-5\t6e2\n7\t8\t9\n")));
  check_three(
      sprout::read_path_file(dir.write("semi.csv", "Z;X;Y\r\n3;1;2\r\n600;4.5;-5\r\n9;7;8\r\n")));
  check_three(sprout::read_path_file(dir.write("semi-bare.csv", "1;2;3\n4.5;-5;6e2\n7;8;9\n")));
}

TEST_CASE(
    "path_io: a CSV header without x, y or z, or with one twice, names the line and columns") {
  sprout::test::TempDir dir;
  check_refused(dir.write("noz.csv", "x,y,alt\n1,2,3\n4,5,6\n"), "path",
                {"line 1", "no 'z' column", "x, y, alt"});
  check_refused(dir.write("twice.csv", "x,y,z,X\n1,2,3,4\n"), "path",
                {"line 1", "'x' twice", "columns 1 and 4"});
  check_refused(dir.write("lat.csv", "lat,lon,alt\n1,2,3\n"), "path", {"no 'x' column"});
  // A cell at fault is named by its line, column and the header's name for it.
  const auto bad = dir.write("bad.csv", "t,z,x,y\n0,3,1,2\n1,abc,4,5\n");
  check_refused(bad, "path", {"line 3", "column 2 (z)", "'abc'", "not a finite number"});
  check_refused(dir.write("narrow.csv", "t,x,y,z\n0,1,2,3\n1,4,5\n"), "path",
                {"line 3", "expected 4 columns (t,x,y,z", "got 3"});
}

TEST_CASE("path_io: eval reads a spreadsheet's CSV and notes the columns it ignores") {
  sprout::test::TempDir dir;
  // The straight start-target line of paper, as t;Z;X;Y with a byte-order mark and CRLF.
  const auto line = sprout::straight_path(sprout::resolve_scenario("paper"), 5);
  std::string text =
      "\xEF\xBB\xBF"
      "t;Z;X;Y\r\n";
  for (std::size_t i = 0; i < line.size(); ++i) {
    char row[160];
    std::snprintf(row, sizeof row, "%zu;%.17g;%.17g;%.17g\r\n", i, line[i].z(), line[i].x(),
                  line[i].y());
    text += row;
  }
  const auto file = dir.write("track.csv", text);
  const std::string command = sprout::test::quoted(SPROUT_CLI_PATH) + " eval --path " +
                              sprout::test::quoted(file.string()) + " >" +
                              sprout::test::quoted(dir.file("out.json").string()) + " 2>" +
                              sprout::test::quoted(dir.file("err.txt").string());
  REQUIRE(std::system(command.c_str()) == 0);
  const auto report = nlohmann::json::parse(sprout::test::read_text(dir.file("out.json")));
  CHECK(report.at("waypoints") == 5);
  const std::string err = sprout::test::read_text(dir.file("err.txt"));
  CHECK(contains(err, "note: "));
  CHECK(contains(err, "ignored column 't' (column 1)"));
}

TEST_CASE("path_io: a refused CSV with an ignored column gives the error line only") {
  sprout::test::TempDir dir;
  const auto file = dir.write("far.csv", "t,x,y,z\n0,1,2,3\n1,4,5,6\n");
  const auto r =
      sprout::test::run_sprout(dir, "eval --path " + sprout::test::quoted(file.string()));
  sprout::test::check_bad_input(r, {"path", "start"});
}
