#pragma once
// A planning scenario: the box, the endpoints, the UAV, the cost-model constants, the threats and
// the terrain (cost-model §1). Fields a file leaves out take the paper's defaults.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/geo_reference.hpp"
#include "sprout/scenario/height_field.hpp"
#include "sprout/scenario/terrain_sources.hpp"
#include "sprout/scenario/threat.hpp"

namespace sprout {

class ThreatIndex;  // threat_index.hpp

struct Bounds {
  Vec3 min{0, 0, 0};
  Vec3 max{1045, 879, 400};
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

struct UavSpec {
  double speed = 20;          // v_u, m/s
  double safe_radius = 10;    // R_u, m
  double max_yaw_deg = 45;    // phi_max
  double max_pitch_deg = 45;  // theta_max
};

enum class AltitudeReference { absolute, terrain };

struct AltitudeSpec {
  double min = 100;             // h_min, m
  double max = 400;             // h_max, m
  double cost_per_meter = 0.5;  // h_k
  AltitudeReference reference = AltitudeReference::absolute;
};

struct ManeuverSpec {
  double yaw_coeff = 0.6;    // K_t
  double pitch_coeff = 0.4;  // K_c
};

// b1..b4 of eq. 12. [decision] all 1: the paper does not print them.
struct Weights {
  double length = 1, altitude = 1, threat = 1, maneuver = 1;
};

struct EvaluationSpec {
  std::size_t samples = 100;  // N, waypoints of a final path [decision]
  double threat_step = 1.0;   // Delta s, spacing of check nodes, m [decision]
};

enum class TerrainKind { none, synthetic, dem };

struct TerrainSpec {
  TerrainKind kind = TerrainKind::none;
  SyntheticTerrainSpec synthetic;  // kind == synthetic (its box is the scenario's x/y bounds)
  DemSpec dem;                     // kind == dem (file resolved against the scenario's folder)
};

struct Scenario {
  std::string name = "unnamed";
  Bounds bounds;
  Vec3 start{100, 100, 300};
  Vec3 target{850, 750, 250};
  UavSpec uav;
  AltitudeSpec altitude;
  ManeuverSpec maneuver;
  Weights weights;
  // The weights of terms that are not built in (a plugin's), by name: the scenario file's
  // "weights" beyond the four. Each replaces the weight the term is added with
  // (Objective::add_term); one that names no term of the objective is refused once the plugins
  // are in (require_known_weights).
  std::map<std::string, double> term_weights;
  EvaluationSpec evaluation;
  std::vector<Threat> threats = paper_threats();  // a file without "threats" gets Table 1's
  TerrainSpec terrain_spec;
  GeoSpec geo;  // where the local frame is on the Earth; optional (mission export needs it)
  // Plugin files the scenario's cost terms come from, resolved against the scenario's folder;
  // the front ends load them as they load --plugin files.
  std::vector<std::filesystem::path> plugins;

  // Derived when the scenario is built (build_derived); read-only afterwards.
  std::vector<ThreatZone> zones;
  // The zones' spatial index (threat_index.hpp); shared by copies, which have the same zones.
  std::shared_ptr<const ThreatIndex> threat_index;
  std::shared_ptr<const HeightField> terrain;  // null when the scenario has no terrain

  // Terrain height under (x, y), 0 without terrain.
  double ground(double x, double y) const { return terrain ? terrain->height(x, y) : 0.0; }
  // Altitude of p as the altitude band reads it (cost-model §1 altitude.reference).
  double altitude_of(const Vec3& p) const {
    return altitude.reference == AltitudeReference::terrain ? p.z() - ground(p.x(), p.y()) : p.z();
  }
};

// Checks the fields on their own (signs, orders, ranges); throws InputError naming the first bad
// one. Runs before build_derived so that a bad terrain spec is refused before it is generated.
void validate_fields(const Scenario& scenario);

// Fills zones (derived radii) and their index, and loads or generates the terrain. Throws
// InputError on a terrain that cannot be read.
void build_derived(Scenario& scenario);

// validate_fields, then the endpoints against the box, the altitude band, the threats and the
// terrain. Throws InputError naming the first bad field. Requires build_derived first.
void validate(const Scenario& scenario);

}  // namespace sprout
