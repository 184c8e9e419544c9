// The GDAL module (sprout/scenario/gdal_module.hpp) is loaded only when a DEM is read: a plan over
// generated terrain never maps GDAL, a plan over a DEM loads the module from beside
// libsprout_core, and without it the error names the file. Each check runs the real `sprout` in a
// process of its own: this test binary links GDAL itself (to write its fixtures), so whether GDAL
// is loaded here says nothing.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "sprout/base/version.hpp"

using namespace sprout::test;

namespace {

#ifdef SPROUT_GDAL_MODULE
constexpr bool kShared = true;
constexpr const char* kModule = SPROUT_GDAL_MODULE;
constexpr const char* kCore = SPROUT_CORE_LIBRARY;
constexpr const char* kForeignModule = SPROUT_FOREIGN_MODULE;  // of "sprout 0.0.0"
#else
constexpr bool kShared = false;  // a static build: the module is linked into the core
constexpr const char* kModule = "";
constexpr const char* kCore = "";
constexpr const char* kForeignModule = "";
#endif

#define SPROUT_SKIP_WITHOUT_MODULE()                                        \
  if (!kShared) {                                                           \
    MESSAGE("SKIPPED: a static build links the GDAL module into the core"); \
    return;                                                                 \
  }

// The glibc loader, asked (LD_DEBUG=files) to report every shared object it maps, dlopen'ed
// ones too, on stderr: "file=libgdal.so.32 [0];  needed by .../libsprout_gdal.so [0]".
Run run_traced(const TempDir& dir, const std::string& args) {
  return run_sprout(dir, args, "LD_DEBUG=files");
}

// An ESRI ASCII grid over the paper's box (50 m cells, node centres from (0, 0)): a slope from
// 20 m in the west to 125 m in the east.
std::string slope_grid() {
  std::ostringstream grid;
  grid << "ncols 22\nnrows 19\nxllcorner -25\nyllcorner -25\ncellsize 50\n";
  for (int r = 0; r < 19; ++r) {
    for (int c = 0; c < 22; ++c) grid << 20 + 5 * c << ' ';
    grid << '\n';
  }
  return grid.str();
}

// The paper's box, start and target over that grid, with one threat in the way.
std::filesystem::path write_dem_scenario(const TempDir& dir) {
  dir.write("slope.asc", slope_grid());
  const json scenario = {{"name", "slope"},
                         {"bounds", {{"x", {0, 1045}}, {"y", {0, 879}}, {"z", {0, 400}}}},
                         {"start", {100, 100, 300}},
                         {"target", {850, 750, 250}},
                         {"threats", {{{"center", {480, 420, 300}}, {"radius", 30}}}},
                         {"terrain", {{"type", "dem"}, {"file", "slope.asc"}}}};
  return dir.write("slope.json", scenario.dump());
}

}  // namespace

TEST_CASE("gdal module: a plan over generated terrain never maps GDAL") {
  SPROUT_SKIP_WITHOUT_MODULE();
  TempDir dir;
  const Run r = run_traced(
      dir, "plan paper --iterations 20 -q --out " + quoted(dir.file("result.json").string()));
  check_clean(r);
  REQUIRE(r.code == 0);
  // The loader did report: the core is there (by its name, as `sprout` needs it), so an absence
  // below means something.
  REQUIRE(contains(r.err, "file=" + std::filesystem::path(kCore).filename().string() + " "));
  CHECK_FALSE(contains(r.err, "libsprout_gdal"));
  CHECK_FALSE(contains(r.err, "libgdal.so"));
  CHECK(parse_json(read_text(dir.file("result.json"))).at("status") == "feasible");
}

TEST_CASE("gdal module: a plan over a DEM loads it from beside the core and plans") {
  SPROUT_SKIP_WITHOUT_MODULE();
  TempDir dir;
  const auto scenario = write_dem_scenario(dir);
  const auto result = dir.file("result.json");
  const Run r =
      run_traced(dir, "plan " + quoted(scenario.string()) + " --iterations 30 --seed 2 -q --out " +
                          quoted(result.string()));
  check_clean(r);
  REQUIRE(r.code == 0);
  CHECK(contains(r.err, "file=" + std::string(kModule) + " [0];  dynamically loaded by"));
  CHECK(contains(r.err, "file=libgdal.so"));
  const json j = parse_json(read_text(result));
  CHECK(j.at("status") == "feasible");
  REQUIRE(j.at("path").size() == 100);
  CHECK(j.at("path").front() == json::array({100.0, 100.0, 300.0}));
  CHECK(j.at("path").back() == json::array({850.0, 750.0, 250.0}));

  // The terrain planned over is the grid's.
  const Run validated = run_sprout(dir, "validate " + quoted(scenario.string()));
  REQUIRE(validated.code == 0);
  CHECK(contains(validated.out,
                 "terrain  22 x 19 nodes, cell 50.000 m, heights 20.000 .. 125.000 m"));
}

TEST_CASE("gdal module: a core without it beside says which file is missing") {
  SPROUT_SKIP_WITHOUT_MODULE();
  TempDir dir;
  const auto scenario = write_dem_scenario(dir);
  // A copy of the core alone, found first through LD_LIBRARY_PATH (searched before the run path
  // of `sprout`): the module must be looked for beside this copy, where it is not.
  const auto lonely = dir.file("lib");
  std::filesystem::create_directories(lonely);
  std::filesystem::copy_file(kCore, lonely / std::filesystem::path(kCore).filename());
  const Run r = run_sprout(dir, "validate " + quoted(scenario.string()),
                           "LD_LIBRARY_PATH=" + quoted(lonely.string()));
  // Not bad input but a broken installation: the command's internal error (exit 3).
  CAPTURE(r.err);
  CHECK(r.exited);
  CHECK(r.code == 3);
  const std::string missing = (lonely / std::filesystem::path(kModule).filename()).string();
  CHECK(contains(r.err, "DEM support (GDAL), the module '" + missing + "', cannot be loaded: "));
  CHECK(contains(r.err, "No such file or directory"));  // dlerror()'s own words

  // Generated terrain needs no module, so the same copy validates it.
  CHECK(run_sprout(dir, "validate paper", "LD_LIBRARY_PATH=" + quoted(lonely.string())).code == 0);
}

TEST_CASE("gdal module: one of another sprout version is refused") {
  SPROUT_SKIP_WITHOUT_MODULE();
  TempDir dir;
  const auto scenario = write_dem_scenario(dir);
  const auto mixed = dir.file("lib");
  std::filesystem::create_directories(mixed);
  std::filesystem::copy_file(kCore, mixed / std::filesystem::path(kCore).filename());
  const auto module = mixed / std::filesystem::path(kModule).filename();
  std::filesystem::copy_file(kForeignModule, module);
  const Run r = run_sprout(dir, "validate " + quoted(scenario.string()),
                           "LD_LIBRARY_PATH=" + quoted(mixed.string()));
  CAPTURE(r.err);
  CHECK(r.exited);
  CHECK(r.code == 3);
  CHECK(contains(r.err, "the module '" + module.string() +
                            "', cannot be loaded: it belongs to sprout 0.0.0, this is sprout " +
                            sprout::kVersion));
}
