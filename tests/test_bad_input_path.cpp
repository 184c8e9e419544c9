// Bad-input catalogue, path files for `sprout eval --path`: too few points, non-numbers, wrong
// shapes, endpoints that are not start and target, absurd lengths and sizes.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bad_input.hpp"

namespace {

using sprout::test::BadInput;
using sprout::test::check_cli_refuses;
using sprout::test::quoted;
using sprout::test::TempDir;

// The paper scenario's start and target, as CSV lines.
const std::string kStartRow = "100,100,300\n";
const std::string kTargetRow = "850,750,250\n";

std::string eval_args(const TempDir& dir, const std::filesystem::path& path) {
  return "eval paper --path " + quoted(path.string()) + " --out " +
         quoted(dir.file("out.json").string());
}

void check_path_catalogue(const std::vector<BadInput>& table, const std::string& extension) {
  TempDir dir;
  for (const auto& entry : table) {
    const auto file = dir.write("path" + extension, entry.text);
    check_cli_refuses(dir, entry.what, eval_args(dir, file), entry.words);
  }
}

}  // namespace

TEST_CASE("bad input: CSV path files") {
  check_path_catalogue(
      {
          {"an empty path file", "", {"path", "at least 2 points", "got 0"}},
          {"a header only", "x,y,z\n", {"path", "at least 2 points", "got 0"}},
          {"one CSV point", kStartRow, {"path", "at least 2 points", "got 1"}},
          {"a word", kStartRow + "a,b,c\n" + kTargetRow, {"path", "line 2", "'a'"}},
          {"nan", kStartRow + "nan,5,5\n" + kTargetRow, {"path", "line 2", "not a finite number"}},
          {"inf",
           kStartRow + "500,inf,5\n" + kTargetRow,
           {"path", "line 2", "not a finite number"}},
          {"1e999 in CSV",
           kStartRow + "500,500,1e999\n" + kTargetRow,
           {"path", "line 2", "not a finite"}},
          {"a number with trailing junk",
           kStartRow + "500,500,300m\n" + kTargetRow,
           {"path", "line 2", "'300m'"}},
          {"an empty cell", kStartRow + "500,,300\n" + kTargetRow, {"path", "line 2"}},
          {"two columns", kStartRow + "500,500\n" + kTargetRow, {"path", "line 2", "3 columns"}},
          {"four columns",
           kStartRow + "500,500,300,1\n" + kTargetRow,
           {"path", "line 2", "3 columns"}},
          {"a first point that is not the start",
           "0,0,300\n" + kTargetRow,
           {"path", "first point", "start"}},
          {"a last point that is not the target",
           kStartRow + "850,750,260\n",
           {"path", "last point", "target"}},
          // A detour of 2 x 10^7 m at threat_step 1 m: more check nodes than any evaluation may
          // visit.
          {"a detour of 20 000 km",
           kStartRow + "1e7,100,300\n" + kTargetRow,
           {"path", "limit of 4000000 check nodes"}},
      },
      ".csv");
}

TEST_CASE("bad input: JSON path files") {
  // 100 000 levels of nesting where a coordinate should be: named by type, never printed.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  check_path_catalogue(
      {
          {"malformed JSON in a path", R"({"path": [[100, 100, 300],)", {"path", "not valid JSON"}},
          {"no path array", R"({"cost": 1})", {"path", "\"path\" array"}},
          {"a path that is a number", R"({"path": 5})", {"path", "\"path\" array"}},
          {"a point of two numbers",
           R"({"path": [[100, 100], [850, 750, 250]]})",
           {"path[0]", "[x, y, z]"}},
          {"a string coordinate",
           R"([[100, 100, 300], [500, "5", 5], [850, 750, 250]])",
           {"path[1]", "expected finite numbers", "string"}},
          {"a nested coordinate",
           "[[100, 100, 300], [" + deep + ", 5, 5], [850, 750, 250]]",
           {"path[1]", "expected finite numbers", "array"}},
          {"1e999 in JSON",
           R"({"path": [[100, 100, 300], [500, 500, 1e999], [850, 750, 250]]})",
           {"path", "not valid JSON", "1e999"}},
          {"one JSON point", R"({"path": [[100, 100, 300]]})", {"path", "at least 2 points"}},
          {"endpoints swapped",
           R"([[850, 750, 250], [100, 100, 300]])",
           {"path", "first point", "start"}},
      },
      ".json");
}

TEST_CASE("path check nodes: a detour just under the limit is still evaluated") {
  // 2 x 1.9e6 m at threat_step 1 m: 3.8 million check nodes, under the 4 million of the limit.
  TempDir dir;
  const auto file = dir.write("detour.csv", kStartRow + "1.9e6,100,300\n" + kTargetRow);
  const auto r = sprout::test::run_sprout(dir, eval_args(dir, file));
  sprout::test::check_clean(r);
  CAPTURE(r.err);
  CHECK(r.code == 0);
  CHECK(std::filesystem::exists(dir.file("out.json")));
}

TEST_CASE("bad input: path files that are missing, folders, or too large") {
  TempDir dir;
  check_cli_refuses(dir, "a missing path file", eval_args(dir, dir.file("missing.csv")),
                    {"path", "missing.csv", "does not exist"});
  std::filesystem::create_directory(dir.file("folder.csv"));
  check_cli_refuses(dir, "a folder as path file", eval_args(dir, dir.file("folder.csv")),
                    {"path", "folder.csv", "is a directory"});
  // 1 000 001 points (7 MB of CSV).
  std::string many;
  many.reserve(8000000);
  many += kStartRow;
  for (int i = 0; i < 999999; ++i) many += "500,500,300\n";
  many += kTargetRow;
  check_cli_refuses(dir, "1 000 001 points", eval_args(dir, dir.write("many.csv", many)),
                    {"path", "limit of path points"});
  // 101 MB of zeros, made as a sparse file: refused before it is read whole.
  const auto huge = dir.write("huge.csv", "");
  std::filesystem::resize_file(huge, 101u * 1024 * 1024);
  check_cli_refuses(dir, "a 101 MB path file", eval_args(dir, huge),
                    {"path", "100 MB", "limit of path files"});
}

TEST_CASE("bad input: scenario files that are folders") {
  TempDir dir;
  std::filesystem::create_directory(dir.file("folder.json"));
  sprout::test::check_refused_by_every_command(dir, "a folder as scenario file",
                                               dir.file("folder.json"),
                                               {"scenario", "folder.json", "is a directory"});
}
