#include "sprout/pagmo/pareto_report.hpp"

#include <cstdio>
#include <sstream>

#include "sprout/figures/svg_figures.hpp"
#include "sprout/io/evaluation_json.hpp"
#include "sprout/pagmo/pareto_figure.hpp"
#include "sprout/report/result_json.hpp"

namespace sprout::pagmo_adapter {
namespace {

double weighted_sum(const ParetoMember& m, const std::vector<double>& w) {
  double z = 0;
  for (std::size_t k = 0; k < w.size(); ++k) z += w[k] * m.objectives[k];
  return z;
}

std::string fixed(double x, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

std::string csv_number(double x) {
  if (!std::isfinite(x)) return "";
  char b[48];
  std::snprintf(b, sizeof b, "%.10g", x);
  return b;
}

// Joins the parts with a stream: g++ 12 warns falsely (-Wrestrict) on chained string `+`.
template <class... Parts>
std::string joined(const Parts&... parts) {
  std::ostringstream s;
  (s << ... << parts);
  return s.str();
}

std::string weights_text(const std::vector<double>& w) {
  std::ostringstream s;
  for (std::size_t k = 0; k < w.size(); ++k) s << (k ? "," : "") << csv_number(w[k]);
  return s.str();
}

}  // namespace

std::vector<Highlight> front_highlights(const ParetoResult& result,
                                        const std::vector<double>& weights) {
  std::vector<Highlight> out;
  if (result.front.empty()) return out;
  auto add = [&](std::size_t member, const std::string& label, const std::string& short_label) {
    for (auto& h : out) {
      if (h.member != member) continue;
      h.label += ", " + label;
      return;
    }
    out.push_back({member, label, short_label, series_colour(out.size())});
  };
  const std::size_t optimum = weighted_optimum(result, weights);
  add(optimum, joined("weighted-sum optimum (b = ", weights_text(weights), ")"), "optimum");
  for (std::size_t k = 0; k < result.objective_names.size(); ++k) {
    std::size_t least = 0;
    for (std::size_t i = 1; i < result.front.size(); ++i) {
      if (result.front[i].objectives[k] < result.front[least].objectives[k]) least = i;
    }
    add(least, joined("least ", result.objective_names[k]), joined("min Z", k + 1));
  }
  return out;
}

std::string pareto_members_csv(const ParetoResult& result, const std::vector<double>& weights) {
  std::ostringstream s;
  s << "member,weighted,Z";
  for (const auto& n : result.objective_names) s << "," << n;
  s << ",weighted_optimum,min_threat_clearance,min_terrain_clearance,max_yaw_deg,max_pitch_deg\n";
  const std::size_t optimum = result.front.empty() ? 0 : weighted_optimum(result, weights);
  for (std::size_t i = 0; i < result.front.size(); ++i) {
    const ParetoMember& m = result.front[i];
    s << i << "," << csv_number(weighted_sum(m, weights)) << "," << csv_number(m.evaluation.total);
    for (double v : m.objectives) s << "," << csv_number(v);
    const SafetyReport& r = m.evaluation.safety;
    s << "," << (i == optimum ? 1 : 0) << "," << csv_number(r.min_threat_clearance) << ","
      << csv_number(r.min_terrain_clearance) << "," << csv_number(r.max_yaw_deg) << ","
      << csv_number(r.max_pitch_deg) << "\n";
  }
  return s.str();
}

std::string pareto_paths_csv(const ParetoResult& result) {
  std::ostringstream s;
  s << "member,waypoint,x,y,z\n";
  for (std::size_t i = 0; i < result.front.size(); ++i) {
    const Waypoints& p = result.front[i].path;
    for (std::size_t k = 0; k < p.size(); ++k) {
      s << i << "," << k << "," << csv_number(p[k].x()) << "," << csv_number(p[k].y()) << ","
        << csv_number(p[k].z()) << "\n";
    }
  }
  return s.str();
}

nlohmann::json pareto_json(const ParetoResult& result, const std::vector<double>& weights) {
  nlohmann::json members = nlohmann::json::array();
  for (std::size_t i = 0; i < result.front.size(); ++i) {
    const ParetoMember& m = result.front[i];
    nlohmann::json j = evaluation_to_json(m.evaluation);
    j["member"] = i;
    j["objectives"] = m.objectives;
    j["weighted"] = weighted_sum(m, weights);
    j["path"] = points_to_json(m.path);
    j["control_points"] = points_to_json(m.control_points);
    members.push_back(std::move(j));
  }
  nlohmann::json highlights = nlohmann::json::array();
  for (const auto& h : front_highlights(result, weights)) {
    highlights.push_back({{"member", h.member}, {"label", h.label}});
  }
  return {{"objectives", result.objective_names},
          {"scenario_weights", result.weights},
          {"weights", weights},
          {"weighted_optimum", result.front.empty()
                                   ? nlohmann::json(nullptr)
                                   : nlohmann::json(weighted_optimum(result, weights))},
          {"highlights", highlights},
          {"front_size", result.front.size()},
          {"feasible_in_population", result.feasible_in_population},
          {"population", result.population},
          {"evaluations", result.evaluations},
          {"timing_ms", result.seconds * 1000.0},
          {"members", members}};
}

std::string pareto_scatter_svg(const ParetoResult& result, const std::vector<double>& weights,
                               const std::string& title) {
  std::vector<std::vector<double>> points;
  for (const auto& m : result.front) points.push_back(m.objectives);
  std::vector<std::string> names;
  for (std::size_t k = 0; k < result.objective_names.size(); ++k) {
    names.push_back(joined("Z", k + 1, " ", result.objective_names[k]));
  }
  std::vector<MarkedMember> marked;
  for (const auto& h : front_highlights(result, weights)) {
    marked.push_back({h.member, h.label, h.colour});
  }
  return pairwise_scatter_svg(title, names, points, marked);
}

std::string pareto_top_view_svg(const ParetoResult& result, const std::vector<double>& weights,
                                const Scenario& scenario) {
  std::vector<LabelledPath> paths;
  for (const auto& h : front_highlights(result, weights)) {
    const ParetoMember& m = result.front[h.member];
    paths.push_back({joined(h.short_label, ": Z ", fixed(m.evaluation.total, 0)), m.path, false});
  }
  return top_view_svg(joined("Pareto front members on '", scenario.name, "'"), scenario, paths);
}

}  // namespace sprout::pagmo_adapter
