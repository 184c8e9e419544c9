#include "sprout/bench/bench_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sprout/figures/svg_figures.hpp"
#include "sprout/io/evaluation_json.hpp"
#include "sprout/report/result_json.hpp"

namespace sprout {
namespace {

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "–";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

std::vector<std::string> scenario_names(const BenchResult& r) {
  std::vector<std::string> names;
  for (const auto& s : r.summaries) {
    if (names.empty() || names.back() != s.scenario) names.push_back(s.scenario);
  }
  return names;
}

}  // namespace

std::string bench_markdown(const BenchResult& r) {
  std::ostringstream out;
  if (r.interrupted) {
    out << "Interrupted: the table holds the runs made before the stop request.\n\n";
  }
  for (const auto& name : scenario_names(r)) {
    const BenchSummary* first = nullptr;
    for (const auto& s : r.summaries) {
      if (s.scenario == name && !first) first = &s;
    }
    out << "### " << name << "\n\n"
        << "| seeder | best Z | median Z | worst Z | feasible runs | median iterations to 1 % | "
           "median time, s | time / "
        << first->seeder << " | median evaluations |\n"
        << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& s : r.summaries) {
      if (s.scenario != name) continue;
      const double ratio = first->median_seconds > 0 ? s.median_seconds / first->median_seconds : 0;
      out << "| " << s.seeder << " | " << fixed(s.best, 1) << " | " << fixed(s.median, 1) << " | "
          << fixed(s.worst, 1) << " | " << s.feasible_runs << "/" << s.runs << " | "
          << fixed(s.median_iterations_to_1pct, 0) << " | " << fixed(s.median_seconds, 3) << " | "
          << fixed(ratio, 2) << " | " << fixed(s.median_evaluations, 0) << " |\n";
    }
    out << "\n";
  }
  return out.str();
}

std::string bench_csv(const BenchResult& r) {
  std::ostringstream out;
  out << "scenario,seeder,seed,feasible,total,length,altitude,threat,maneuver,iterations,"
         "evaluations,iterations_to_1pct,seconds,route,routes\n";
  for (const auto& run : r.runs) {
    out << run.scenario << "," << run.seeder << "," << run.seed << ","
        << (run.feasible ? "true" : "false");
    if (run.feasible) {
      out << "," << fixed(run.best.total, 6);
      for (const char* t : {"length", "altitude", "threat", "maneuver"}) {
        out << "," << fixed(run.best.term(t), 6);
      }
    } else {
      out << ",,,,,";
    }
    out << "," << run.iterations << "," << run.evaluations << "," << run.iterations_to_1pct << ","
        << fixed(run.seconds, 6) << "," << run.route << "," << run.routes << "\n";
  }
  return out.str();
}

nlohmann::json bench_json(const BenchResult& r) {
  using nlohmann::json;
  json runs = json::array();
  for (const auto& run : r.runs) {
    json history = json::array();
    for (double z : run.history) history.push_back(finite_or_null(z));
    json j = {{"scenario", run.scenario},
              {"seeder", run.seeder},
              {"seed", run.seed},
              {"feasible", run.feasible},
              {"iterations", run.iterations},
              {"evaluations", run.evaluations},
              {"iterations_to_1pct", run.iterations_to_1pct},
              {"seconds", run.seconds},
              {"history", history}};
    // As in plan's result JSON: why no path was found, or what went wrong on the way.
    if (!run.message.empty()) j["message"] = run.message;
    if (run.feasible) {
      j["evaluation"] = evaluation_to_json(run.best);
      j["path"] = points_to_json(run.best_path);
      j["route"] = run.route;
      j["routes"] = run.routes;
    }
    runs.push_back(j);
  }
  json summaries = json::array();
  for (const auto& s : r.summaries) {
    json history = json::array();
    for (double z : s.median_history) history.push_back(finite_or_null(z));
    summaries.push_back({{"scenario", s.scenario},
                         {"seeder", s.seeder},
                         {"runs", s.runs},
                         {"feasible_runs", s.feasible_runs},
                         {"best", finite_or_null(s.best)},
                         {"median", finite_or_null(s.median)},
                         {"worst", finite_or_null(s.worst)},
                         {"median_iterations_to_1pct", s.median_iterations_to_1pct},
                         {"median_seconds", s.median_seconds},
                         {"median_evaluations", s.median_evaluations},
                         {"median_history", history}});
  }
  return {{"summaries", summaries}, {"runs", runs}, {"interrupted", r.interrupted}};
}

std::string bench_convergence_svg(const BenchResult& r, const std::string& scenario) {
  std::vector<Series> series;
  for (const auto& s : r.summaries) {
    if (s.scenario == scenario) series.push_back({s.seeder, s.median_history});
  }
  return convergence_svg("median Z of the first-ranked path per iteration: " + scenario, series);
}

std::string bench_top_view_svg(const BenchResult& r, const Scenario& scenario) {
  std::vector<LabelledPath> paths;
  for (const auto& s : r.summaries) {
    if (s.scenario != scenario.name || s.feasible_runs == 0) continue;
    const BenchRun& best = r.runs[s.best_run];
    paths.push_back({s.seeder + " (Z " + fixed(best.best.total, 0) + ")", best.best_path, false});
  }
  return top_view_svg("best path of each seeder: " + scenario.name, scenario, paths);
}

}  // namespace sprout
