// The fuzzers' corpora replayed in the normal suite: every seed, and every input a fuzzer once
// crashed on or stalled on (tests/fuzz/corpus/<target>/finding-*, slow-*), must be accepted or
// refused as bad input, never crash or throw anything else. Runs under the sanitizers too
// (scripts/test).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fuzz/fuzz_inputs.hpp"

namespace {

using sprout::test::read_text;

std::vector<std::filesystem::path> corpus(const std::string& target) {
  const auto dir = std::filesystem::path(SPROUT_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / target;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::string& target, const std::function<void(const std::string&)>& input) {
  const auto files = corpus(target);
  REQUIRE(files.size() >= 3);  // the hand-made seeds are there
  for (const auto& file : files) {
    CAPTURE(file.string());
    CHECK_NOTHROW(input(read_text(file)));
  }
}

}  // namespace

TEST_CASE("fuzz corpus: every scenario input is accepted or refused as bad input") {
  replay("scenario", sprout::fuzz::scenario_input);
}

TEST_CASE("fuzz corpus: every path input is accepted or refused as bad input") {
  replay("path", [](const std::string& text) { (void)sprout::fuzz::path_input(text); });
}

TEST_CASE("fuzz corpus: the GPX and GeoJSON seeds reach the evaluation, through the frame") {
  // Without the stand-in frame both would be refused at once (GPX needs a scenario with "geo"),
  // and the fuzzer would never get past their first element.
  const auto dir = std::filesystem::path(SPROUT_SOURCE_DIR) / "tests/fuzz/corpus/path";
  for (const char* seed : {"seed-track.gpx", "seed-line.geojson"}) {
    CAPTURE(seed);
    CHECK(sprout::fuzz::path_input(read_text(dir / seed)));
  }
}

TEST_CASE("fuzz corpus: every DEM input is read or refused as bad input") {
  replay("dem", sprout::fuzz::dem_input);
}
