#pragma once
// What `sprout pareto` writes about a front (docs/pagmo.md): the members as CSV and JSON, their
// paths, the pairwise scatter of the objectives and a top view of a few members.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "sprout/pagmo/pareto_front.hpp"

namespace sprout::pagmo_adapter {

// The members worth a look: the weighted-sum optimum for `weights`, then the member least in each
// objective, with a label and a colour shared by the scatter and the top view. A member that is
// several of these is shown once, with every label.
struct Highlight {
  std::size_t member;
  std::string label;        // for the scatter's legend, e.g. "least threat"
  std::string short_label;  // for the top view's narrower legend, e.g. "min Z3"
  std::string colour;
};
std::vector<Highlight> front_highlights(const ParetoResult& result,
                                        const std::vector<double>& weights);

// One row per member: member, weighted (sum w_i Z_i), Z (the scenario's weights), Z_1..Z_T,
// weighted_optimum (1 for the optimum), min_threat_clearance, min_terrain_clearance, max_yaw_deg,
// max_pitch_deg.
std::string pareto_members_csv(const ParetoResult& result, const std::vector<double>& weights);
// member, waypoint, x, y, z: every member's path.
std::string pareto_paths_csv(const ParetoResult& result);
// Everything: the run, the weights, and per member its objectives, Z, safety, path and control
// points.
nlohmann::json pareto_json(const ParetoResult& result, const std::vector<double>& weights);
std::string pareto_scatter_svg(const ParetoResult& result, const std::vector<double>& weights,
                               const std::string& title);
std::string pareto_top_view_svg(const ParetoResult& result, const std::vector<double>& weights,
                                const Scenario& scenario);

}  // namespace sprout::pagmo_adapter
