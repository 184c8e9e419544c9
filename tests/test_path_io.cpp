// Path files for `sprout eval`: CSV and JSON, their errors, the endpoint check, the straight line.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/io/scenario_io.hpp"
#include "test_support.hpp"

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
  try {
    const auto path = sprout::read_path_file(file);
    FAIL_CHECK("accepted a bad path file, " << path.size() << " points");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    CHECK(e.field() == field);
    for (const auto& w : words) {
      CAPTURE(w);
      CHECK(contains(what, w));
    }
  } catch (const std::exception& e) {
    FAIL_CHECK("threw a non-InputError: " << std::string(e.what()));
  }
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
  check_refused(dir.write("semi.csv", "1;2;3\n4;5;6\n"), "path", {"line 1", "3 columns"});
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
