#include "sprout/batch/ompl_log.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace sprout {
namespace {

std::string real(double x) {
  if (!std::isfinite(x)) return "";  // the parser reads an empty value as NULL
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// One line of the log holds no line break: a name with one would end its entry early.
std::string one_line_text(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

}  // namespace

std::vector<std::string> ompl_experiments(const MergeTable& table) {
  std::vector<std::string> names;
  for (const auto& s : table.summaries) {
    if (names.empty() || names.back() != s.scenario) names.push_back(s.scenario);
  }
  return names;
}

std::string ompl_log(const MergeTable& table, const std::string& scenario,
                     const OmplLogHeader& header) {
  std::vector<const MergeSummary*> planners;
  for (const auto& s : table.summaries) {
    if (s.scenario == scenario) planners.push_back(&s);
  }
  std::size_t runs = 0, tasks = 0;
  double total_seconds = 0;
  std::uint64_t first_seed = 0;
  bool seeded = false;
  bool same_count = true;
  for (const auto* p : planners) {
    if (p != planners.front() && p->statistics.runs != planners.front()->statistics.runs) {
      same_count = false;
    }
    tasks += p->tasks;
  }
  for (const auto& r : table.rows) {
    if (r.scenario != scenario || !r.planned) continue;
    ++runs;
    total_seconds += r.seconds;
    if (!seeded) first_seed = r.seed;
    seeded = true;
  }
  std::ostringstream out;
  // The first line's first word is the library and its last the version, as OMPL writes them.
  out << "sprout version " << header.version << "\n"
      << "Experiment " << one_line_text(scenario) << "\n"
      << "2 experiment properties\n"
      << "tasks INTEGER = " << tasks << "\n"
      << "planned_runs INTEGER = " << runs << "\n"
      << "Running on " << one_line_text(header.host) << "\n"
      << "Starting at " << header.date << "\n"
      << "<<<|\n"
      << "sprout batch: scenario " << one_line_text(scenario) << ", " << planners.size()
      << " configuration(s)\n"
      << "|>>>\n"
      << "<<<|\n"
      << "|>>>\n"
      << first_seed << " is the random seed\n"
      << "0 seconds per run\n"
      << "0 MB per run\n";
  if (same_count && !planners.empty()) {
    out << planners.front()->statistics.runs << " runs per planner\n";
  }
  out << real(total_seconds) << " seconds spent to collect the data\n"
      << "0 enum types\n"
      << planners.size() << " planners\n";
  for (const auto* p : planners) {
    out << one_line_text(p->configuration) << "\n"
        << "0 common properties\n"
        << "11 properties for each run\n"
        << "seed INTEGER\n"
        << "solved BOOLEAN\n"
        << "cost REAL\n"
        << "length REAL\n"
        << "altitude REAL\n"
        << "threat REAL\n"
        << "maneuver REAL\n"
        << "time REAL\n"
        << "evaluations INTEGER\n"
        << "iterations_to_1pct INTEGER\n"
        << "line INTEGER\n"
        << p->statistics.runs << " runs\n";
    for (const auto& r : table.rows) {
      if (r.scenario != scenario || r.configuration != p->configuration || !r.planned) continue;
      const auto value = [&](double v) { return r.feasible ? real(v) : std::string(); };
      out << r.seed << "; " << (r.feasible ? 1 : 0) << "; " << value(r.total) << "; "
          << value(r.length) << "; " << value(r.altitude) << "; " << value(r.threat) << "; "
          << value(r.maneuver) << "; " << real(r.seconds) << "; " << r.evaluations << "; "
          << r.iterations_to_1pct << "; " << r.line << "; \n";
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace sprout
