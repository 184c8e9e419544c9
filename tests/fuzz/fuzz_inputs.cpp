#include "fuzz_inputs.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "sprout/base/input_error.hpp"
#include "sprout/io/evaluation_json.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/terrain_sources.hpp"

namespace sprout::fuzz {
namespace {

// Relative DEM names in a fuzzed scenario resolve here, where nothing exists, so that the fuzzer
// never reads whatever lies in the working directory.
constexpr const char* kNowhere = "/nonexistent-sprout-fuzz";

void require(bool property, const char* what) {
  if (!property) throw std::logic_error(what);
}

// Paths of more check nodes than this are not evaluated. Their evaluation is the same code as a
// short path's, looped longer, and the coverage instrumentation makes each node cost a
// microsecond or two: a path at the limit of sprout eval would take seconds and look like a hang.
constexpr double kMaxFuzzedCheckNodes = 1 << 18;

double check_nodes(const Scenario& s, const Waypoints& path) {
  double nodes = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    nodes += segment_steps((path[j + 1] - path[j]).norm(), s.evaluation.threat_step) + 1;
  }
  return nodes;
}

// The evaluation the command line would report; its JSON must be writable. False when the path
// is too long to evaluate here.
bool evaluate_and_report(const std::shared_ptr<const Scenario>& scenario, const Waypoints& path) {
  if (check_nodes(*scenario, path) > kMaxFuzzedCheckNodes) return false;
  const Objective objective(scenario);
  const Evaluation e = objective.evaluate(path);
  // (A feasible path may still cost +inf: huge weights overflow, which is the user's business.)
  require(e.feasible || std::isinf(e.total), "an infeasible path costs +inf");
  (void)evaluation_to_json(e).dump();
  return true;
}

// Rasters of more values or bands than this are not read. The reader handles them correctly (the
// normal suite covers its limits with large files) but takes seconds under the sanitizers, which
// stalls the fuzzer and looks like a hang.
constexpr double kMaxFuzzedValues = 4.0 * 1024 * 1024;
constexpr int kMaxFuzzedBands = 1000;  // the reader's own limit

bool declares_large_raster(const std::string& file) {
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GDALDatasetH dataset =
      GDALOpenEx(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  CPLPopErrorHandler();
  if (dataset == nullptr) return false;
  const int bands = GDALGetRasterCount(dataset);
  const double values =
      static_cast<double>(GDALGetRasterXSize(dataset)) * GDALGetRasterYSize(dataset) * bands;
  GDALClose(dataset);
  return values > kMaxFuzzedValues || bands > kMaxFuzzedBands;
}

// GPX and GeoJSON paths are read only for a scenario with "geo". This frame stands in for one (a
// plane tangent at paper-geo's origin, 1e5 m a degree; the real one is GeographicLib's, in the
// mission library, which the fuzzers do not link), so that both parsers and their conversion to
// x, y, z are fuzzed as well as the CSV and JSON readers.
class TangentPlaneFrame final : public GeoFrame {
 public:
  GeoPoint to_geodetic(const Vec3& p) const override {
    return {kLat + p.y() / kMetresPerDegree, kLon + p.x() / kMetresPerDegree, p.z()};
  }
  Vec3 to_local(const GeoPoint& g) const override {
    return {(g.lon_deg - kLon) * kMetresPerDegree, (g.lat_deg - kLat) * kMetresPerDegree,
            g.alt_amsl};
  }

 private:
  static constexpr double kLat = -10.509, kLon = 105.6096, kMetresPerDegree = 1e5;
};

const std::shared_ptr<const Scenario>& paper() {
  static const auto scenario = std::make_shared<const Scenario>(resolve_scenario("paper"));
  return scenario;
}

}  // namespace

void configure_gdal() {
  static std::once_flag once;
  std::call_once(once, [] {
    CPLSetConfigOption("GDAL_CACHEMAX", "64");  // MB; the default is 5 % of the machine's memory
    CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR");
    CPLSetConfigOption("GDAL_HTTP_TIMEOUT", "1");  // should a VRT name a URL
    GDALAllRegister();
  });
}

void scenario_input(const std::string& text) {
  configure_gdal();
  Scenario s;
  try {
    s = parse_scenario_text(text, "fuzz.json", kNowhere);
  } catch (const InputError&) {
    return;
  }
  // What validate prints, it must be able to write, and read back as the same scenario.
  const nlohmann::json written = scenario_to_json(s);
  (void)written.dump();
  try {
    (void)parse_scenario(written, kNowhere);
  } catch (const InputError& e) {
    throw std::logic_error(std::string("an accepted scenario's JSON is refused: ") + e.what());
  }
  auto scenario = std::make_shared<const Scenario>(std::move(s));
  (void)evaluate_and_report(scenario, straight_path(*scenario, scenario->evaluation.samples));
}

bool path_input(const std::string& text) {
  configure_gdal();
  try {
    static const TangentPlaneFrame frame;
    const Waypoints path = parse_path_text(text, "fuzz-path", nullptr, &frame);
    require(path.size() >= 2, "a parsed path has at least 2 points");
    for (const Vec3& p : path) require(p.allFinite(), "a parsed path's points are finite");
    require_endpoints(*paper(), path);
    require_check_node_budget(*paper(), path);
    return evaluate_and_report(paper(), path);
  } catch (const InputError&) {
    return false;
  }
}

void dem_input(const std::string& bytes) {
  configure_gdal();
  const std::string file = "/vsimem/sprout-fuzz-dem";
  // GDAL reads the bytes in place (no copy, not freed by GDAL).
  VSILFILE* handle = VSIFileFromMemBuffer(
      file.c_str(), reinterpret_cast<GByte*>(const_cast<char*>(bytes.data())), bytes.size(), FALSE);
  require(handle != nullptr, "GDAL makes an in-memory file");
  VSIFCloseL(handle);
  if (declares_large_raster(file)) {
    VSIUnlink(file.c_str());
    return;
  }
  for (const bool file_order : {true, false}) {
    DemSpec spec;
    spec.file = file;
    if (file_order) spec.cell_size = 1.0;
    try {
      const HeightField f = read_dem(spec);
      require(f.rows() >= 2 && f.cols() >= 2, "a DEM has at least 2 x 2 nodes");
      const double h = f.height(0.5 * (f.origin_x() + f.max_x()), 0.5 * (f.origin_y() + f.max_y()));
      require(h >= 0 && h <= f.max_height(), "the terrain lies between 0 and its highest node");
    } catch (const InputError&) {
    }
  }
  VSIUnlink(file.c_str());
}

}  // namespace sprout::fuzz
