#include "sprout/batch/merge_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "sprout/base/constants.hpp"
#include "sprout/batch/result_store.hpp"
#include "sprout/io/evaluation_json.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout {
namespace {

using nlohmann::json;

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

std::string number_text(double x) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The parts of a configuration besides seeder and refiner, each as "name value".
std::vector<std::pair<std::string, std::string>> configuration_parts(const BatchTask& t) {
  std::string weights, settings;
  for (const auto& [term, w] : t.weights) {
    weights += (weights.empty() ? "" : ",") + term + "=" + number_text(w);
  }
  for (const auto& s : t.settings) settings += (settings.empty() ? "" : " ") + s;
  return {{"iterations", std::to_string(t.iterations)},
          {"evaluations", std::to_string(t.evaluations)},
          {"time_limit", number_text(t.time_limit)},
          {"weights", weights},
          {"set", settings}};
}

std::string method_of(const BatchTask& t) {
  return t.refine == "none" ? t.seeder : t.seeder + " + " + resolve_refiner_alias(t.refine);
}

double number_or(const json& j, const char* key, double otherwise) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : otherwise;
}

void read_plan(MergeRow& row, const json& doc) {
  row.planned = doc.contains("status") && doc.contains("cost");
  if (!row.planned) return;
  row.feasible = doc.value("status", "") == "feasible";
  const json& cost = doc["cost"];
  if (row.feasible && cost.is_object()) {
    row.total = number_or(cost, "total", kInfinity);
    row.length = number_or(cost, "length", 0);
    row.altitude = number_or(cost, "altitude", 0);
    row.threat = number_or(cost, "threat", 0);
    row.maneuver = number_or(cost, "maneuver", 0);
  }
  row.evaluations = static_cast<std::size_t>(number_or(doc, "evaluations", 0));
  if (doc.contains("history") && doc["history"].is_array()) {
    for (const auto& z : doc["history"])
      row.history.push_back(z.is_number() ? z.get<double>() : kInfinity);
  }
  if (row.feasible) row.iterations_to_1pct = history_iterations_to_within(row.history, 0.01);
  // As bench counts a run: seeding plus refinement, the stages' own clocks.
  if (doc.contains("timing_ms") && doc["timing_ms"].is_object()) {
    const json& t = doc["timing_ms"];
    row.seconds = (number_or(t, "seed", 0) + number_or(t, "refine", 0)) / 1000.0;
  }
}

}  // namespace

MergeTable merge_results(const Manifest& manifest, const std::filesystem::path& folder) {
  MergeTable table;
  // Which parts of the configurations vary across the manifest: only those name them.
  std::map<std::string, std::set<std::string>> values;
  for (const auto& e : manifest.entries) {
    if (!e.task) continue;
    for (const auto& [name, value] : configuration_parts(*e.task)) values[name].insert(value);
  }
  for (const auto& e : manifest.entries) {
    MergeRow row;
    row.line = e.line;
    row.index = e.index;
    row.key = e.key;
    if (e.task) {
      const BatchTask& t = *e.task;
      row.scenario = t.scenario;
      row.seeder = t.seeder;
      row.refine = t.refine;
      row.seed = t.seed;
      row.iterations = t.iterations;
      row.configuration = method_of(t);
      for (const auto& [name, value] : configuration_parts(t)) {
        if (values[name].size() > 1) row.configuration += " [" + name + " " + value + "]";
      }
    }
    const StoredResult stored = read_stored_result(batch_result_file(folder, e.key));
    if (stored.state != StoredResult::State::missing) {
      const json& task = stored.document["task"];
      row.status = task.value("status", "");
      row.exit_code = task.value("exit_code", -1);
      row.reason = task.value("reason", "");
      row.host = task.value("host", "");
      row.start = task.value("start", "");
      row.end = task.value("end", "");
      read_plan(row, stored.document);
      // As bench's refined rows: the history is the seeding's, the refined Z its last word.
      if (row.feasible && row.refine != "none" && !row.history.empty()) {
        row.history.back() = row.total;
      }
    }
    if (row.status == "done") ++table.done;
    if (row.status == "failed") ++table.failed;
    if (row.status == "missing") ++table.missing;
    table.rows.push_back(std::move(row));
  }

  // Groups: scenarios in order of first appearance, and in each its configurations so.
  std::vector<std::string> scenarios;
  std::map<std::string, std::vector<std::string>> configurations;
  for (const auto& r : table.rows) {
    if (r.scenario.empty()) continue;  // a line without a task
    auto& configs = configurations[r.scenario];
    if (configs.empty()) scenarios.push_back(r.scenario);
    if (std::find(configs.begin(), configs.end(), r.configuration) == configs.end()) {
      configs.push_back(r.configuration);
    }
  }
  for (const auto& scenario : scenarios) {
    for (const auto& configuration : configurations[scenario]) {
      MergeSummary s;
      s.scenario = scenario;
      s.configuration = configuration;
      std::vector<RunFigures> figures;
      for (const auto& r : table.rows) {
        if (r.scenario != scenario || r.configuration != configuration) continue;
        ++s.tasks;
        if (r.status == "missing") ++s.missing;
        if (!r.planned) {
          if (r.status == "failed") ++s.failed;
          continue;
        }
        figures.push_back({r.feasible, r.total, r.seconds, static_cast<double>(r.evaluations),
                           static_cast<double>(r.iterations_to_1pct), &r.history});
      }
      s.statistics = run_statistics(figures);
      table.summaries.push_back(std::move(s));
    }
  }
  return table;
}

std::string merge_csv(const MergeTable& table) {
  std::ostringstream out;
  out << "line,id,scenario,configuration,seeder,refine,seed,iterations,status,exit_code,feasible,"
         "total,length,altitude,threat,maneuver,evaluations,iterations_to_1pct,seconds,reason\n";
  for (const auto& r : table.rows) {
    const bool has_task = !r.scenario.empty();
    out << r.line << "," << csv_field(r.key) << "," << csv_field(r.scenario) << ","
        << csv_field(r.configuration) << "," << csv_field(r.seeder) << "," << csv_field(r.refine)
        << "," << (has_task ? std::to_string(r.seed) : "") << ","
        << (has_task ? std::to_string(r.iterations) : "") << "," << r.status << ","
        << (r.exit_code >= 0 ? std::to_string(r.exit_code) : "") << ","
        << (r.planned ? (r.feasible ? "true" : "false") : "");
    if (r.feasible) {
      for (double v : {r.total, r.length, r.altitude, r.threat, r.maneuver}) {
        out << "," << fixed(v, 6);
      }
    } else {
      out << ",,,,,";
    }
    if (r.planned) {
      out << "," << r.evaluations << "," << r.iterations_to_1pct << "," << fixed(r.seconds, 6);
    } else {
      out << ",,,";
    }
    out << "," << csv_field(r.reason) << "\n";
  }
  return out.str();
}

json merge_json(const MergeTable& table) {
  json rows = json::array();
  for (const auto& r : table.rows) {
    json j = {{"line", r.line}, {"index", r.index}, {"id", r.key}, {"status", r.status}};
    if (!r.scenario.empty()) {
      j["scenario"] = r.scenario;
      j["configuration"] = r.configuration;
      j["seeder"] = r.seeder;
      j["refine"] = r.refine;
      j["seed"] = r.seed;
      j["iterations"] = r.iterations;
    }
    if (r.exit_code >= 0) {
      j["exit_code"] = r.exit_code;
      j["host"] = r.host;
      j["start"] = r.start;
      j["end"] = r.end;
    }
    if (!r.reason.empty()) j["reason"] = r.reason;
    if (r.planned) {
      j["feasible"] = r.feasible;
      if (r.feasible) {
        j["cost"] = {{"total", r.total},
                     {"length", r.length},
                     {"altitude", r.altitude},
                     {"threat", r.threat},
                     {"maneuver", r.maneuver}};
      }
      j["evaluations"] = r.evaluations;
      j["iterations_to_1pct"] = r.iterations_to_1pct;
      j["seconds"] = r.seconds;
    }
    rows.push_back(std::move(j));
  }
  json summaries = json::array();
  for (const auto& s : table.summaries) {
    const RunStatistics& st = s.statistics;
    json history = json::array();
    for (double z : st.median_history) history.push_back(finite_or_null(z));
    summaries.push_back({{"scenario", s.scenario},
                         {"configuration", s.configuration},
                         {"tasks", s.tasks},
                         {"failed", s.failed},
                         {"missing", s.missing},
                         {"runs", st.runs},
                         {"feasible_runs", st.feasible_runs},
                         {"best", finite_or_null(st.best)},
                         {"median", finite_or_null(st.median)},
                         {"worst", finite_or_null(st.worst)},
                         {"median_iterations_to_1pct", st.median_iterations_to_1pct},
                         {"median_seconds", st.median_seconds},
                         {"median_evaluations", st.median_evaluations},
                         {"median_history", history}});
  }
  return {{"tasks", {{"done", table.done}, {"failed", table.failed}, {"missing", table.missing}}},
          {"summaries", summaries},
          {"rows", rows}};
}

}  // namespace sprout
