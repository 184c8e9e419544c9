#include "path_exports.hpp"

#include <cmath>
#include <cstdio>

#include "sprout/base/input_error.hpp"
#include "sprout/mission/geo_frame.hpp"
#include "sprout/mission/mission.hpp"
#include "sprout/mission/mission_formats.hpp"
#include "sprout/mission/mission_summary.hpp"
#include "sprout/mission/path_thinning.hpp"

namespace sprout::cli {
namespace {

AltitudeFrame frame_of(const std::string& name) {
  if (name == "relative") return AltitudeFrame::relative;
  if (name == "amsl") return AltitudeFrame::amsl;
  throw InputError("--altitude-frame", "must be relative (above home) or amsl, got '" + name + "'");
}

std::string clearance_metres_text(double metres) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f m", metres);
  return text;
}

// The thinned mission's lowest leg, when it is below --min-clearance: thinning has put back every
// waypoint that could lift it, so that leg is one of the path's own.
void require_min_clearance(const PathExportOptions& o, const Waypoints& path,
                           const ThinnedPath& thinned) {
  if (!o.min_clearance) return;
  const std::size_t leg = lowest_leg(thinned.legs);
  const LegClearance& low = thinned.legs[leg];
  if (low.metres >= *o.min_clearance) return;
  char where[128];
  std::snprintf(where, sizeof where, "(%.2f, %.2f, %.2f)", low.where.x(), low.where.y(),
                low.where.z());
  throw InputError(
      "--min-clearance",
      "the path cannot keep " + clearance_metres_text(*o.min_clearance) +
          " above the ground, even with every waypoint kept: its worst leg, waypoint " +
          std::to_string(thinned.kept[leg]) + " to " + std::to_string(thinned.kept[leg + 1]) +
          " of " + std::to_string(path.size()) + ", flies " + clearance_metres_text(low.metres) +
          " above it at " + where + "; no mission file was written");
}

}  // namespace

std::vector<OutputFile> PathExportOptions::requested() const {
  std::vector<OutputFile> files;
  for (const auto& [option, path] : {std::pair<const char*, const std::string&>{"--csv", csv},
                                     {"--plan", plan},
                                     {"--wpl", wpl},
                                     {"--geojson", geojson}}) {
    if (!path.empty()) files.push_back({option, path, ""});
  }
  return files;
}

void add_path_export_options(CLI::App& command, PathExportOptions& o) {
  command.add_option("--csv", o.csv, "Write the waypoints as CSV x,y,z with a header (-: stdout)");
  command.add_option("--plan", o.plan, "Write a QGroundControl mission (.plan); needs \"geo\"");
  command.add_option("--wpl", o.wpl, "Write a QGC WPL 110 mission (text); needs \"geo\"");
  command.add_option("--geojson", o.geojson, "Write a GeoJSON LineString [lon, lat, alt]");
  command
      .add_option("--thin", o.thin,
                  "Mission waypoints: drop those within this many metres of the leg (0: keep all)")
      ->capture_default_str();
  command
      .add_option("--altitude-frame", o.altitude_frame,
                  "Mission altitudes: relative (above home, MAVLink frame 3) or amsl (frame 0)")
      ->capture_default_str();
  command.add_option_function<double>(
      "--min-clearance", [&o](const double& metres) { o.min_clearance = metres; },
      "Mission legs: metres each keeps above the ground, checked densely; waypoints are put back "
      "to keep it, and a path that cannot is refused (default: the plan's uav.safe_radius rule)");
}

void check_path_exports(const PathExportOptions& o, const Scenario& scenario) {
  frame_of(o.altitude_frame);
  if (!(o.thin >= 0) || !std::isfinite(o.thin) || o.thin > 1e4) {
    throw InputError("--thin", "must be a distance between 0 and 10000 m");
  }
  if (o.min_clearance) {
    if (!std::isfinite(*o.min_clearance) || *o.min_clearance < 0 || *o.min_clearance > 1e4) {
      throw InputError("--min-clearance", "must be a height between 0 and 10000 m");
    }
    if (!o.wants_mission()) {
      throw InputError("--min-clearance",
                       "applies to the mission legs: add --plan, --wpl or --geojson");
    }
  }
  if (o.wants_mission()) make_geo_frame(scenario.geo);  // throws "geo: is required ..."
}

void check_outputs(const PathExportOptions& o, const Scenario& scenario,
                   const CommonOptions& common, const std::string& svg, const std::string& html) {
  check_path_exports(o, scenario);
  // The result JSON first: a later "-" (stdout) is refused as taken by it.
  std::vector<OutputFile> outputs;
  if (common.json_on_stdout()) outputs.push_back({"--out", "-", ""});
  if (common.out_is_file()) outputs.push_back({"--out", common.out, ""});
  for (auto& f : o.requested()) outputs.push_back(f);
  if (!svg.empty()) outputs.push_back({"--svg", svg, ""});
  if (!html.empty()) outputs.push_back({"--html", html, ""});
  check_output_paths(outputs);
}

std::vector<OutputFile> path_export_files(const PathExportOptions& o, const Scenario& scenario,
                                          const Waypoints& path,
                                          std::optional<MissionSummary>* summary) {
  std::vector<OutputFile> files;
  if (!o.csv.empty()) files.push_back({"--csv", o.csv, path_csv(path)});
  if (!o.wants_mission()) return files;
  const ThinnedPath thinned = thin_path(scenario, path, o.thin, o.min_clearance);
  require_min_clearance(o, path, thinned);
  const Mission mission = make_mission(scenario, thinned.points, frame_of(o.altitude_frame));
  if (!o.plan.empty()) files.push_back({"--plan", o.plan, qgc_plan_text(mission)});
  if (!o.wpl.empty()) files.push_back({"--wpl", o.wpl, qgc_wpl_text(mission)});
  if (!o.geojson.empty()) {
    files.push_back({"--geojson", o.geojson, geojson_text(mission, scenario.name)});
  }
  if (summary)
    *summary = summarise_mission(scenario, path, thinned, o.thin, o.altitude_frame, mission,
                                 o.min_clearance);
  return files;
}

std::string path_csv(const Waypoints& path) {
  std::string text = "x,y,z\n";
  char line[128];
  for (const auto& p : path) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", p.x(), p.y(), p.z());
    text += line;
  }
  return text;
}

}  // namespace sprout::cli
