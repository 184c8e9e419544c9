// Scenario checks: each names the field and the problem (the command line exits 2 on them).
#include <cmath>
#include <sstream>

#include "sprout/base/input_error.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {
namespace {

// A straight line across the box has at most this many check nodes: a million is a 1000 km box at
// 1 m, or a 10 km box at 1 cm. It keeps every evaluation of a path inside the box bounded (a
// seeder evaluates thousands of paths), well below kMaxSegmentSteps.
constexpr double kMaxDiagonalCheckNodes = 1e6;

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string fmt(const Vec3& p) {
  return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) + ")";
}

void require_positive(double x, const std::string& field) {
  if (!(x > 0)) throw InputError(field, "must be positive, got " + fmt(x));
}

void require_non_negative(double x, const std::string& field) {
  if (!(x >= 0)) throw InputError(field, "must not be negative, got " + fmt(x));
}

void check_bounds(const Bounds& b) {
  const char* axes[] = {"bounds.x", "bounds.y", "bounds.z"};
  for (int i = 0; i < 3; ++i) {
    if (!(b.max[i] > b.min[i])) {
      throw InputError(axes[i], "must be [low, high] with low < high, got [" + fmt(b.min[i]) +
                                    ", " + fmt(b.max[i]) + "]");
    }
  }
}

void check_threat(const Threat& t, const std::string& field) {
  require_positive(t.radius, field + ".radius");
  if (t.hard_radius) require_positive(*t.hard_radius, field + ".hard_radius");
  if (t.danger_radius) require_positive(*t.danger_radius, field + ".danger_radius");
  if (t.hard_radius && t.danger_radius && *t.danger_radius < *t.hard_radius) {
    throw InputError(
        field + ".danger_radius",
        "must be at least hard_radius (" + fmt(*t.hard_radius) + "), got " + fmt(*t.danger_radius));
  }
  if (t.shape == ThreatShape::cylinder && !(t.z_max > t.z_min)) {
    throw InputError(field + ".z_max",
                     "must be above z_min (" + fmt(t.z_min) + "), got " + fmt(t.z_max));
  }
}

// An endpoint must be a place a UAV can stand: in the box, in the altitude band, clear of every
// threat's hard radius and above the terrain by the safe radius.
void check_endpoint(const Scenario& s, const Vec3& p, const std::string& field) {
  if (!s.bounds.contains(p)) {
    throw InputError(field, fmt(p) + " is outside the bounds box");
  }
  double alt = s.altitude_of(p);
  if (alt < s.altitude.min || alt > s.altitude.max) {
    throw InputError(field, fmt(p) + " has altitude " + fmt(alt) + ", outside altitude [" +
                                fmt(s.altitude.min) + ", " + fmt(s.altitude.max) + "]");
  }
  for (std::size_t i = 0; i < s.zones.size(); ++i) {
    double l = 0;
    if (s.zones[i].distance(p, l) && l <= s.zones[i].radii.hard) {
      throw InputError(field, fmt(p) + " lies inside the hard radius (" +
                                  fmt(s.zones[i].radii.hard) + " m) of threats[" +
                                  std::to_string(i) + "]");
    }
  }
  if (s.terrain) {
    double ground = s.terrain->height(p.x(), p.y());
    if (p.z() < ground + s.uav.safe_radius) {
      throw InputError(field, fmt(p) + " is below the terrain (" + fmt(ground) +
                                  " m) plus the safe radius (" + fmt(s.uav.safe_radius) + " m)");
    }
  }
}

// A DEM must cover the box's x-y rectangle. Up to one cell short on a side is allowed: a map of
// n pixels read one pixel to a metre spans n - 1 metres between its first and last node (the
// paper's 1045 x 879 map covers [0, 1044] x [0, 878] of its [0, 1045] x [0, 879] box), and the
// terrain continues its edge beyond the grid.
void check_dem_covers_bounds(const Scenario& s) {
  if (s.terrain_spec.kind != TerrainKind::dem || !s.terrain) return;
  const HeightField& t = *s.terrain;
  const double slack = t.cell_size() * (1 + 1e-9);
  const bool covers =
      t.origin_x() <= s.bounds.min.x() + slack && t.max_x() >= s.bounds.max.x() - slack &&
      t.origin_y() <= s.bounds.min.y() + slack && t.max_y() >= s.bounds.max.y() - slack;
  if (!covers) {
    throw InputError("terrain.file",
                     "'" + s.terrain_spec.dem.file + "' covers x [" + fmt(t.origin_x()) + ", " +
                         fmt(t.max_x()) + "] y [" + fmt(t.origin_y()) + ", " + fmt(t.max_y()) +
                         "], less than the bounds x [" + fmt(s.bounds.min.x()) + ", " +
                         fmt(s.bounds.max.x()) + "] y [" + fmt(s.bounds.min.y()) + ", " +
                         fmt(s.bounds.max.y()) + "] (by more than one cell of " +
                         fmt(t.cell_size()) + " m)");
  }
}

}  // namespace

void validate_fields(const Scenario& s) {
  check_bounds(s.bounds);
  require_positive(s.uav.speed, "uav.speed");
  require_positive(s.uav.safe_radius, "uav.safe_radius");
  if (!(s.uav.max_yaw_deg > 0 && s.uav.max_yaw_deg <= 180)) {
    throw InputError("uav.max_yaw_deg", "must be in (0, 180], got " + fmt(s.uav.max_yaw_deg));
  }
  if (!(s.uav.max_pitch_deg > 0 && s.uav.max_pitch_deg <= 90)) {
    throw InputError("uav.max_pitch_deg", "must be in (0, 90], got " + fmt(s.uav.max_pitch_deg));
  }
  if (!(s.altitude.min < s.altitude.max)) {
    throw InputError("altitude.min", "must be below altitude.max (" + fmt(s.altitude.max) +
                                         "), got " + fmt(s.altitude.min));
  }
  require_non_negative(s.altitude.cost_per_meter, "altitude.cost_per_meter");
  require_non_negative(s.maneuver.yaw_coeff, "maneuver.yaw_coeff");
  require_non_negative(s.maneuver.pitch_coeff, "maneuver.pitch_coeff");
  require_non_negative(s.weights.length, "weights.length");
  require_non_negative(s.weights.altitude, "weights.altitude");
  require_non_negative(s.weights.threat, "weights.threat");
  require_non_negative(s.weights.maneuver, "weights.maneuver");
  if (s.evaluation.samples < 2) throw InputError("evaluation.samples", "must be at least 2");
  require_positive(s.evaluation.threat_step, "evaluation.threat_step");
  // Check nodes per metre of path are 1/threat_step; below 1 cm the node count of a path across
  // the box explodes without any gain in accuracy.
  if (s.evaluation.threat_step < 0.01) {
    throw InputError(
        "evaluation.threat_step",
        "must be at least 0.01 m (the limit of threat_step), got " + fmt(s.evaluation.threat_step));
  }
  const double diagonal = (s.bounds.max - s.bounds.min).norm();
  if (!(diagonal / s.evaluation.threat_step <= kMaxDiagonalCheckNodes)) {
    throw InputError("evaluation.threat_step",
                     fmt(s.evaluation.threat_step) + " m over the bounds box's diagonal of " +
                         fmt(diagonal) + " m gives " + fmt(diagonal / s.evaluation.threat_step) +
                         " check nodes, more than the limit of 1e+06 check nodes across the box");
  }
  for (std::size_t i = 0; i < s.threats.size(); ++i) {
    check_threat(s.threats[i], "threats[" + std::to_string(i) + "]");
  }
  if (s.terrain_spec.kind == TerrainKind::synthetic) {
    require_positive(s.terrain_spec.synthetic.cell_size, "terrain.cell_size");
    require_non_negative(s.terrain_spec.synthetic.max_height, "terrain.max_height");
  }
  if (s.terrain_spec.kind == TerrainKind::dem && s.terrain_spec.dem.cell_size) {
    require_positive(*s.terrain_spec.dem.cell_size, "terrain.cell_size");
  }
}

void validate(const Scenario& s) {
  validate_fields(s);
  for (std::size_t i = 0; i < s.zones.size(); ++i) {
    const auto& r = s.zones[i].radii;
    if (r.danger < r.hard) {
      throw InputError(
          "threats[" + std::to_string(i) + "].danger_radius",
          "must be at least the hard radius (" + fmt(r.hard) + " m), got " + fmt(r.danger));
    }
  }
  check_dem_covers_bounds(s);
  check_endpoint(s, s.start, "start");
  check_endpoint(s, s.target, "target");
  if ((s.start - s.target).norm() < 1e-6) {
    throw InputError("target", "must differ from start, both are " + fmt(s.start));
  }
}

}  // namespace sprout
