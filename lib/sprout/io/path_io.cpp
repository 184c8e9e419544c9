#include "sprout/io/path_io.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sprout/base/input_error.hpp"
#include "sprout/base/text_file.hpp"
#include "sprout/io/path_csv.hpp"
#include "sprout/path/check_nodes.hpp"

namespace sprout {
namespace {

constexpr std::size_t kMaxPoints = 1000000;
// A million points as JSON or CSV at full precision take under 80 MB.
constexpr std::size_t kMaxPathBytes = 100 * 1024 * 1024;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

Waypoints read_json(const std::string& text, const std::string& name) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and overflow such as 1e999
    throw InputError("path", name + " is not valid JSON: " + e.what());
  }
  const nlohmann::json* points = doc.is_array() ? &doc : nullptr;
  if (doc.is_object() && doc.contains("path")) points = &doc["path"];
  if (!points || !points->is_array()) {
    throw InputError("path", name + ": expected a \"path\" array of [x, y, z] points");
  }
  if (points->size() > kMaxPoints) {
    throw InputError("path", name + ": more than 1000000 points (the limit of path points)");
  }
  Waypoints path;
  for (std::size_t i = 0; i < points->size(); ++i) {
    const auto& p = (*points)[i];
    const std::string where = "path[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 3) throw InputError(where, "expected [x, y, z]");
    Vec3 q;
    for (int a = 0; a < 3; ++a) {
      const auto& v = p[static_cast<std::size_t>(a)];
      // A non-number is named by its type: dumping it could print megabytes, or recurse as deep
      // as the user nested it.
      if (!v.is_number())
        throw InputError(where, "expected finite numbers, got " + std::string(v.type_name()));
      if (!std::isfinite(v.get<double>())) {
        throw InputError(where, "expected finite numbers, got " + v.dump());
      }
      q[a] = v.get<double>();
    }
    path.push_back(q);
  }
  return path;
}

}  // namespace

Waypoints parse_path_text(const std::string& text, const std::string& name,
                          std::vector<std::string>* notes) {
  // A UTF-8 byte-order mark, as some editors and spreadsheets write, is not part of the text.
  const std::string body = text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
  const std::string first = trim(body).substr(0, 1);
  Waypoints path =
      (first == "{" || first == "[") ? read_json(body, name) : parse_path_csv(body, name, notes);
  if (path.size() < 2) {
    throw InputError("path",
                     name + ": a path needs at least 2 points, got " + std::to_string(path.size()));
  }
  return path;
}

Waypoints read_path_file(const std::filesystem::path& file, std::vector<std::string>* notes) {
  const std::string text = read_text_file(file, kMaxPathBytes, "path", "the limit of path files");
  return parse_path_text(text, file.string(), notes);
}

void agl_to_absolute(const Scenario& s, Waypoints& path) {
  for (auto& p : path) p.z() += s.ground(p.x(), p.y());
}

void require_endpoints(const Scenario& s, const Waypoints& path) {
  const double tolerance = 1e-6 * std::max(1.0, (s.bounds.max - s.bounds.min).maxCoeff());
  auto same = [&](const Vec3& a, const Vec3& b) {
    return (a - b).cwiseAbs().maxCoeff() <= tolerance;
  };
  auto fmt = [](const Vec3& p) {
    std::ostringstream o;
    o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return o.str();
  };
  if (!same(path.front(), s.start)) {
    throw InputError("path",
                     "the first point " + fmt(path.front()) + " is not the start " + fmt(s.start));
  }
  if (!same(path.back(), s.target)) {
    throw InputError("path",
                     "the last point " + fmt(path.back()) + " is not the target " + fmt(s.target));
  }
}

void require_check_node_budget(const Scenario& s, const Waypoints& path) {
  double nodes = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    nodes += segment_steps((path[j + 1] - path[j]).norm(), s.evaluation.threat_step) + 1;
  }
  if (!(nodes <= static_cast<double>(kMaxPathCheckNodes))) {
    std::ostringstream o;
    o << "its " << nodes << " check nodes (length / evaluation.threat_step) exceed the limit of "
      << kMaxPathCheckNodes << " check nodes of a path";
    throw InputError("path", o.str());
  }
}

Waypoints straight_path(const Scenario& s, std::size_t count) {
  Waypoints path;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = count > 1 ? static_cast<double>(i) / static_cast<double>(count - 1) : 0.0;
    path.push_back(s.start + t * (s.target - s.start));
  }
  if (count > 0) path.back() = s.target;
  return path;
}

}  // namespace sprout
