// Valid scenarios with no feasible path: `plan` ends with exit 1 and a result that says "no
// feasible path" and why, within its time limit (the limit itself is measured by the timing
// binary, tests/timing/), never a hang.
#include <doctest/doctest.h>

#include <sstream>

#include "cli_runner.hpp"

using namespace sprout::test;

namespace {

// An ESRI ASCII grid over the paper's box (50 m cells), flat at 20 m except a ridge of 450 m,
// above h_max = 400, across the whole box between x = 400 and x = 500.
std::string ridge_grid() {
  std::ostringstream grid;
  grid << "ncols 22\nnrows 19\nxllcorner -25\nyllcorner -25\ncellsize 50\n";
  for (int r = 0; r < 19; ++r) {
    for (int c = 0; c < 22; ++c) grid << (c * 50 >= 400 && c * 50 <= 500 ? 450 : 20) << ' ';
    grid << '\n';
  }
  return grid.str();
}

}  // namespace

TEST_CASE("impossible: a terrain ridge above h_max between start and target") {
  TempDir dir;
  dir.write("ridge.asc", ridge_grid());
  const json scenario = {{"name", "ridge"},
                         {"bounds", {{"x", {0, 1045}}, {"y", {0, 879}}, {"z", {0, 500}}}},
                         {"terrain", {{"type", "dem"}, {"file", "ridge.asc"}}}};
  const auto file = dir.write("ridge.json", scenario.dump());
  const auto out = dir.file("r.json");
  for (const char* seeder : {"mspgpp", "pso", "rrt"}) {
    CAPTURE(seeder);
    const Run r =
        run_sprout(dir, "plan " + quoted(file.string()) + " --seeder " + seeder +
                            " --iterations 1000000 --time-limit 1 --out " + quoted(out.string()));
    check_clean(r);
    CHECK(r.code == 1);
    CHECK(contains(r.err, "no feasible path"));
    const json j = parse_json(read_text(out));
    CHECK(j.at("status") == "no feasible path");
    CHECK(j.at("stop_reason") == "time");
    const std::string message = j.at("message");
    CAPTURE(message);
    CHECK((contains(message, "terrain") || contains(message, "altitude") ||
           contains(message, "reached")));
  }
}
