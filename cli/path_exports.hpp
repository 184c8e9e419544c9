#pragma once
// The files a path becomes, for plan and eval: --csv (x,y,z waypoints), and the mission files a
// ground station flies, --plan (QGroundControl), --wpl (QGC WPL 110) and --geojson, from the path
// thinned to --thin metres and checked again with the exact evaluation.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "common_options.hpp"
#include "output.hpp"
#include "sprout/mission/mission_summary.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::cli {

struct PathExportOptions {
  std::string csv, plan, wpl, geojson;
  double thin = 2.0;                        // metres
  std::string altitude_frame = "relative";  // or "amsl"
  // Metres every mission leg keeps above the ground; unset: the plan's own terrain rule only
  // (check nodes uav.safe_radius above the terrain).
  std::optional<double> min_clearance;
  bool wants_mission() const { return !plan.empty() || !wpl.empty() || !geojson.empty(); }
  // The files asked for, without text yet (for check_output_paths).
  std::vector<OutputFile> requested() const;
};

void add_path_export_options(CLI::App& command, PathExportOptions& options);

// Refuses, before any work, what cannot be exported: a mission without the scenario's "geo",
// an unknown --altitude-frame, a bad --thin or --min-clearance. Throws InputError naming the option
// or field.
void check_path_exports(const PathExportOptions& options, const Scenario& scenario);

// check_path_exports, then check_output_paths over these files and the command's --out, --svg
// and --html (any may be empty; --out "-" is stdout).
void check_outputs(const PathExportOptions& options, const Scenario& scenario,
                   const CommonOptions& common, const std::string& svg,
                   const std::string& html = "");

// The files for `path`. `summary` receives the mission's summary (waypoints before and after
// thinning, the exact check of the thinned legs) when a mission file is asked for. Throws
// InputError("--min-clearance", ...) when even the whole path has a leg below it.
std::vector<OutputFile> path_export_files(const PathExportOptions& options,
                                          const Scenario& scenario, const Waypoints& path,
                                          std::optional<MissionSummary>* summary);

// x,y,z with a header, one waypoint a line, full precision.
std::string path_csv(const Waypoints& path);

}  // namespace sprout::cli
