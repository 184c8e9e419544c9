#include "sprout/io/scenario_io.hpp"

#include <cmath>
#include <optional>

#include "sprout/base/input_error.hpp"
#include "sprout/base/text_file.hpp"
#include "sprout/io/geo_io.hpp"
#include "sprout/io/json_fields.hpp"

namespace sprout {
namespace {

// Limits that keep a typo from exhausting memory; each is named in its error message.
constexpr std::size_t kMaxThreats = 10000;
// 10000 threats take about 1 MB of JSON; a parsed document costs ten times its text in memory.
constexpr std::size_t kMaxScenarioBytes = 16 * 1024 * 1024;

void read_bounds(JsonFields& f, Bounds& b) {
  const auto* v = f.member("bounds");
  if (!v) return;
  JsonFields g(*v, f.child_path("bounds"));
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (auto r = g.optional_range(axes[i])) {
      b.min[i] = r->first;
      b.max[i] = r->second;
    }
  }
  g.reject_unknown();
}

void read_uav(JsonFields& f, UavSpec& u) {
  const auto* v = f.member("uav");
  if (!v) return;
  JsonFields g(*v, f.child_path("uav"));
  u.speed = g.number("speed", u.speed);
  u.safe_radius = g.number("safe_radius", u.safe_radius);
  u.max_yaw_deg = g.number("max_yaw_deg", u.max_yaw_deg);
  u.max_pitch_deg = g.number("max_pitch_deg", u.max_pitch_deg);
  g.reject_unknown();
}

void read_altitude(JsonFields& f, AltitudeSpec& a) {
  const auto* v = f.member("altitude");
  if (!v) return;
  JsonFields g(*v, f.child_path("altitude"));
  a.min = g.number("min", a.min);
  a.max = g.number("max", a.max);
  a.cost_per_meter = g.number("cost_per_meter", a.cost_per_meter);
  if (auto r = g.optional_string("reference")) {
    if (*r == "absolute") {
      a.reference = AltitudeReference::absolute;
    } else if (*r == "terrain") {
      a.reference = AltitudeReference::terrain;
    } else {
      throw InputError(g.child_path("reference"),
                       "must be \"absolute\" or \"terrain\", got \"" + *r + "\"");
    }
  }
  g.reject_unknown();
}

void read_maneuver(JsonFields& f, ManeuverSpec& m) {
  const auto* v = f.member("maneuver");
  if (!v) return;
  JsonFields g(*v, f.child_path("maneuver"));
  m.yaw_coeff = g.number("yaw_coeff", m.yaw_coeff);
  m.pitch_coeff = g.number("pitch_coeff", m.pitch_coeff);
  g.reject_unknown();
}

// The four built-in terms by name, and any other name as a plugin term's weight
// (Scenario::term_weights), checked against the objective's terms once the plugins are loaded
// (require_known_weights).
void read_weights(JsonFields& f, Weights& w, std::map<std::string, double>& term_weights) {
  const auto* v = f.member("weights");
  if (!v) return;
  JsonFields g(*v, f.child_path("weights"));
  w.length = g.number("length", w.length);
  w.altitude = g.number("altitude", w.altitude);
  w.threat = g.number("threat", w.threat);
  w.maneuver = g.number("maneuver", w.maneuver);
  for (const auto& item : v->items()) {
    const std::string& name = item.key();
    if (name == "length" || name == "altitude" || name == "threat" || name == "maneuver") continue;
    if (auto weight = g.optional_number(name)) term_weights[name] = *weight;
  }
  g.reject_unknown();
}

// Plugin files, each relative to the scenario's folder unless absolute.
void read_plugins(JsonFields& f, std::vector<std::filesystem::path>& plugins,
                  const std::filesystem::path& base_dir) {
  const auto* v = f.member("plugins");
  if (!v) return;
  if (!v->is_array()) throw InputError(f.child_path("plugins"), "expected an array of file names");
  for (std::size_t i = 0; i < v->size(); ++i) {
    const auto& item = (*v)[i];
    const std::string field = f.child_path("plugins") + "[" + std::to_string(i) + "]";
    if (!item.is_string() || item.get<std::string>().empty()) {
      throw InputError(field, "expected the file name of a plugin");
    }
    const std::filesystem::path file = item.get<std::string>();
    plugins.push_back(file.is_absolute() ? file : base_dir / file);
  }
}

// An endpoint: [x, y, z] with z absolute, or {"x", "y", "z"} likewise, or {"x", "y", "agl"} with
// the height above the terrain, which becomes absolute once the terrain is built (to_absolute).
struct Endpoint {
  Vec3 point;
  std::optional<double> agl;
};

std::optional<Endpoint> read_endpoint(JsonFields& f, const std::string& key) {
  const auto* v = f.member(key);
  if (!v) return std::nullopt;
  if (!v->is_object()) {
    if (auto p = f.optional_point3(key)) return Endpoint{*p, std::nullopt};
  }
  JsonFields g(*v, f.child_path(key));
  Endpoint e;
  const auto x = g.optional_number("x"), y = g.optional_number("y");
  if (!x || !y) throw InputError(f.child_path(key), "needs \"x\" and \"y\"");
  const auto z = g.optional_number("z");
  e.agl = g.optional_number("agl");
  if (z.has_value() == e.agl.has_value()) {
    throw InputError(f.child_path(key),
                     "needs exactly one of \"z\" (absolute) and \"agl\" (above the terrain)");
  }
  e.point = Vec3(*x, *y, z ? *z : *e.agl);
  g.reject_unknown();
  return e;
}

void to_absolute(const std::optional<Endpoint>& e, Vec3& point, const Scenario& s) {
  if (e && e->agl) point.z() = *e->agl + s.ground(point.x(), point.y());
}

void read_evaluation(JsonFields& f, EvaluationSpec& e) {
  const auto* v = f.member("evaluation");
  if (!v) return;
  JsonFields g(*v, f.child_path("evaluation"));
  if (auto n = g.optional_integer("samples")) {
    if (*n < 2) throw InputError(g.child_path("samples"), "must be at least 2");
    if (static_cast<double>(*n) > static_cast<double>(kMaxSamples)) {
      throw InputError(g.child_path("samples"), "must be at most " + std::to_string(kMaxSamples) +
                                                    " (the limit of samples)");
    }
    e.samples = static_cast<std::size_t>(*n);
  }
  e.threat_step = g.number("threat_step", e.threat_step);
  g.reject_unknown();
}

Threat read_threat(const nlohmann::json& v, const std::string& path) {
  JsonFields g(v, path);
  Threat t;
  if (auto s = g.optional_string("shape")) {
    if (*s == "sphere") {
      t.shape = ThreatShape::sphere;
    } else if (*s == "cylinder") {
      t.shape = ThreatShape::cylinder;
    } else {
      throw InputError(g.child_path("shape"),
                       "must be \"sphere\" or \"cylinder\", got \"" + *s + "\"");
    }
  }
  if (t.shape == ThreatShape::sphere) {
    auto c = g.optional_point3("center");
    if (!c) throw InputError(g.child_path("center"), "is required: [x, y, z]");
    t.center = *c;
  } else {
    auto c = g.optional_point2or3("center");
    if (!c) throw InputError(g.child_path("center"), "is required: [x, y]");
    // A vertical cylinder has no centre height (z_min and z_max bound it): a third value would
    // be dropped, so it is refused rather than silently ignored.
    if (!std::isnan(c->z())) {
      throw InputError(
          g.child_path("center"),
          "a cylinder's center is [x, y]; its heights are z_min and z_max, got 3 values");
    }
    t.center = Vec3(c->x(), c->y(), 0);
    t.z_min = g.number("z_min", t.z_min);
    t.z_max = g.number("z_max", t.z_max);
  }
  auto r = g.optional_number("radius");
  if (!r) throw InputError(g.child_path("radius"), "is required");
  t.radius = *r;
  t.hard_radius = g.optional_number("hard_radius");
  t.danger_radius = g.optional_number("danger_radius");
  g.reject_unknown();
  return t;
}

void read_threats(JsonFields& f, std::vector<Threat>& threats) {
  const auto* v = f.member("threats");
  if (!v) return;
  if (!v->is_array()) throw InputError("threats", "expected an array of threats");
  if (v->size() > kMaxThreats) {
    throw InputError("threats", "at most 10000 threats are allowed (the limit of threats), got " +
                                    std::to_string(v->size()));
  }
  threats.clear();
  for (std::size_t i = 0; i < v->size(); ++i) {
    threats.push_back(read_threat((*v)[i], "threats[" + std::to_string(i) + "]"));
  }
}

void read_terrain(JsonFields& f, TerrainSpec& spec, const std::filesystem::path& base_dir) {
  const auto* v = f.member("terrain");
  if (!v) {
    spec.kind = TerrainKind::none;
    return;
  }
  JsonFields g(*v, f.child_path("terrain"));
  auto type = g.optional_string("type");
  if (!type) throw InputError("terrain.type", "is required: \"synthetic\", \"dem\" or \"none\"");
  if (*type == "none") {
    spec.kind = TerrainKind::none;
  } else if (*type == "synthetic") {
    spec.kind = TerrainKind::synthetic;
    auto& s = spec.synthetic;
    if (auto seed = g.optional_integer("seed")) {
      if (*seed < 0) throw InputError("terrain.seed", "must not be negative");
      s.seed = static_cast<std::uint64_t>(*seed);
    }
    s.cell_size = g.number("cell_size", s.cell_size);
    if (auto hills = g.optional_integer("hills")) {
      if (*hills < 1 || *hills > 10000) {
        throw InputError("terrain.hills", "must be between 1 and 10000");
      }
      s.hills = static_cast<int>(*hills);
    }
    s.max_height = g.number("max_height", s.max_height);
  } else if (*type == "dem") {
    spec.kind = TerrainKind::dem;
    auto file = g.optional_string("file");
    if (!file || file->empty()) throw InputError("terrain.file", "is required for a DEM terrain");
    std::filesystem::path p(*file);
    spec.dem.file = (p.is_relative() ? base_dir / p : p).lexically_normal().string();
    spec.dem.cell_size = g.optional_number("cell_size");
    if (auto o = g.optional_point2or3("origin")) {
      if (!spec.dem.cell_size) {
        throw InputError("terrain.origin", "needs terrain.cell_size (file-order placement)");
      }
      spec.dem.origin_x = o->x();
      spec.dem.origin_y = o->y();
    }
  } else {
    throw InputError("terrain.type",
                     "must be \"synthetic\", \"dem\" or \"none\", got \"" + *type + "\"");
  }
  g.reject_unknown();
}

}  // namespace

Scenario parse_scenario(const nlohmann::json& document, const std::filesystem::path& base_dir) {
  JsonFields f(document, "");
  Scenario s;
  if (auto name = f.optional_string("name")) s.name = *name;
  f.member("description");  // free text for the reader of the file
  read_bounds(f, s.bounds);
  const auto start = read_endpoint(f, "start");
  const auto target = read_endpoint(f, "target");
  if (start) s.start = start->point;
  if (target) s.target = target->point;
  read_uav(f, s.uav);
  read_altitude(f, s.altitude);
  read_maneuver(f, s.maneuver);
  read_weights(f, s.weights, s.term_weights);
  read_evaluation(f, s.evaluation);
  read_threats(f, s.threats);
  read_terrain(f, s.terrain_spec, base_dir);
  read_geo(f, s.geo);
  read_plugins(f, s.plugins, base_dir);
  f.reject_unknown();
  validate_fields(s);
  build_derived(s);
  to_absolute(start, s.start, s);
  to_absolute(target, s.target, s);
  validate(s);
  resolve_geo(s.geo, s.terrain_spec);
  return s;
}

Scenario parse_scenario_text(const std::string& text, const std::string& source,
                             const std::filesystem::path& base_dir) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse errors, and overflow such as 1e999
    throw InputError("scenario", "'" + source + "' is not valid JSON: " + e.what());
  }
  return parse_scenario(document, base_dir);
}

Scenario load_scenario_file(const std::filesystem::path& file) {
  const std::string text =
      read_text_file(file, kMaxScenarioBytes, "scenario", "the limit of scenario files");
  Scenario s = parse_scenario_text(text, file.string(), file.parent_path());
  if (s.name == "unnamed") s.name = file.stem().string();
  return s;
}

Scenario resolve_scenario(const std::string& file_or_name) {
  if (std::filesystem::exists(file_or_name)) return load_scenario_file(file_or_name);
  for (const auto& name : builtin_scenario_names()) {
    if (name == file_or_name) return parse_scenario(builtin_scenario_document(name), ".");
  }
  throw InputError("scenario", "'" + file_or_name +
                                   "' is neither a file nor a built-in scenario (built-in: paper)");
}

void override_samples(Scenario& scenario, std::size_t samples) {
  if (samples < 2 || samples > kMaxSamples) {
    throw InputError("samples", "must be between 2 and " + std::to_string(kMaxSamples));
  }
  scenario.evaluation.samples = samples;
}

nlohmann::json scenario_to_json(const Scenario& s) {
  using nlohmann::json;
  auto point = [](const Vec3& p) { return json::array({p.x(), p.y(), p.z()}); };
  json j;
  j["name"] = s.name;
  j["bounds"] = {{"x", {s.bounds.min.x(), s.bounds.max.x()}},
                 {"y", {s.bounds.min.y(), s.bounds.max.y()}},
                 {"z", {s.bounds.min.z(), s.bounds.max.z()}}};
  j["start"] = point(s.start);
  j["target"] = point(s.target);
  j["uav"] = {{"speed", s.uav.speed},
              {"safe_radius", s.uav.safe_radius},
              {"max_yaw_deg", s.uav.max_yaw_deg},
              {"max_pitch_deg", s.uav.max_pitch_deg}};
  j["altitude"] = {
      {"min", s.altitude.min},
      {"max", s.altitude.max},
      {"cost_per_meter", s.altitude.cost_per_meter},
      {"reference", s.altitude.reference == AltitudeReference::terrain ? "terrain" : "absolute"}};
  j["maneuver"] = {{"yaw_coeff", s.maneuver.yaw_coeff}, {"pitch_coeff", s.maneuver.pitch_coeff}};
  j["weights"] = {{"length", s.weights.length},
                  {"altitude", s.weights.altitude},
                  {"threat", s.weights.threat},
                  {"maneuver", s.weights.maneuver}};
  for (const auto& [name, weight] : s.term_weights) j["weights"][name] = weight;
  if (!s.plugins.empty()) {
    j["plugins"] = json::array();
    for (const auto& file : s.plugins) j["plugins"].push_back(file.string());
  }
  j["evaluation"] = {{"samples", s.evaluation.samples}, {"threat_step", s.evaluation.threat_step}};
  j["threats"] = json::array();
  for (const auto& t : s.threats) {
    json tj;
    if (t.shape == ThreatShape::sphere) {
      tj["center"] = point(t.center);
    } else {
      tj["shape"] = "cylinder";
      tj["center"] = {t.center.x(), t.center.y()};
      if (std::isfinite(t.z_min)) tj["z_min"] = t.z_min;
      if (std::isfinite(t.z_max)) tj["z_max"] = t.z_max;
    }
    tj["radius"] = t.radius;
    if (t.hard_radius) tj["hard_radius"] = *t.hard_radius;
    if (t.danger_radius) tj["danger_radius"] = *t.danger_radius;
    j["threats"].push_back(tj);
  }
  const auto& ts = s.terrain_spec;
  if (ts.kind == TerrainKind::synthetic) {
    j["terrain"] = {{"type", "synthetic"},
                    {"seed", ts.synthetic.seed},
                    {"cell_size", ts.synthetic.cell_size},
                    {"hills", ts.synthetic.hills},
                    {"max_height", ts.synthetic.max_height}};
  } else if (ts.kind == TerrainKind::dem) {
    j["terrain"] = {{"type", "dem"}, {"file", ts.dem.file}};
    if (ts.dem.cell_size) {
      j["terrain"]["cell_size"] = *ts.dem.cell_size;
      j["terrain"]["origin"] = {ts.dem.origin_x, ts.dem.origin_y};
    }
  }
  if (s.geo.source != GeoSource::none) j["geo"] = geo_to_json(s.geo);
  return j;
}

}  // namespace sprout
