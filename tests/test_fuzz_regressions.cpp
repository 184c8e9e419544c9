// What the fuzzers found, as command-line tests: each input a fuzzer crashed, hung or blew up
// on (kept in tests/fuzz/corpus/<target>/finding-*) is now refused with exit 2 and one line
// naming the field. docs/reliability.md tells each story.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "bad_input.hpp"

namespace {

std::filesystem::path finding(const std::string& target, const std::string& name) {
  return std::filesystem::path(SPROUT_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / target / name;
}

// A scenario over the DEM `file`, in file order.
std::string over_dem(const std::filesystem::path& file) {
  return nlohmann::json{{"terrain", {{"type", "dem"}, {"file", file.string()}, {"cell_size", 1}}}}
      .dump();
}

}  // namespace

TEST_CASE("fuzz finding: DEMs whose layout would take gigabytes or minutes are refused") {
  struct Case {
    std::string file;
    std::vector<std::string> words;
  };
  // 27905 pixel-interleaved bands of 65283 x 4: GDAL wanted 7 GB for one block of band 1.
  // 28516 bands of 768 x 4: within the value limit, but seconds to open and read.
  const std::vector<Case> cases = {
      {"finding-oom-27905-bands.tif", {"terrain.file", "27905 bands", "limit of 1000 bands"}},
      {"finding-slow-28516-bands.tif", {"terrain.file", "28516 bands", "limit of 1000 bands"}},
      // 65535 bands of 3 x 20 pixels: few values, but each open builds 65535 band objects.
      {"finding-slow-65535-bands.tif", {"terrain.file", "65535 bands", "limit of 1000 bands"}},
      // 771 x 65532 pixels declared, hardly any stored: seconds under the sanitizers, refused as
      // truncated.
      {"finding-slow-50m-pixels.tif", {"terrain.file", "could not be read"}},
  };
  sprout::test::TempDir dir;
  for (const auto& c : cases) {
    const auto dem = finding("dem", c.file);
    REQUIRE(std::filesystem::exists(dem));
    sprout::test::check_refused_by_every_command(
        dir, "fuzz finding " + c.file, dir.write("scenario.json", over_dem(dem)), c.words);
  }
}

TEST_CASE("fuzz finding: a path detour of 6 million check nodes is refused") {
  // A 3000 km detour at threat_step 1 m: seconds to evaluate under the sanitizers. The limit of
  // check nodes of a path was lowered from 10^7 to 4 * 10^6 to refuse it.
  const auto path = finding("path", "finding-slow-6e6-check-nodes.csv");
  REQUIRE(std::filesystem::exists(path));
  sprout::test::TempDir dir;
  sprout::test::check_cli_refuses(dir, "fuzz finding finding-slow-6e6-check-nodes.csv",
                                  "eval paper --path " + sprout::test::quoted(path.string()) +
                                      " --out " +
                                      sprout::test::quoted(dir.file("out.json").string()),
                                  {"path", "limit of 4000000 check nodes"});
}
