#include "sprout/objective/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "sprout/base/constants.hpp"
#include "sprout/objective/node_scan.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "sprout/objective/stream_number.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/path/path_angles.hpp"
#include "sprout/scenario/threats_near_kept.hpp"

namespace sprout {
namespace {

// Records one more offender of a kind, keeping the first one's place and the deepest depth.
void note(std::vector<Violation>& list, ViolationKind kind, std::optional<std::size_t> threat,
          std::size_t index, const Vec3& where, double depth) {
  for (auto& v : list) {
    if (v.kind == kind && v.threat == threat) {
      ++v.count;
      v.worst = std::max(v.worst, depth);
      return;
    }
  }
  list.push_back(Violation{kind, threat, 1, index, where, depth, ""});
}

// note() for a threat collision, its entry found through slot (threat -> 1 + place in list, 0
// for none) instead of a search: a line across thousands of threats collides with hundreds.
void note_collision(std::vector<Violation>& list, std::vector<std::size_t>& slot, std::size_t o,
                    std::size_t index, const Vec3& where, double depth) {
  if (slot[o] != 0) {
    Violation& v = list[slot[o] - 1];
    ++v.count;
    v.worst = std::max(v.worst, depth);
    return;
  }
  list.push_back(Violation{ViolationKind::threat_collision, o, 1, index, where, depth, ""});
  slot[o] = list.size();
}

// The message of a violation. Built by appending (stream_number.hpp), not through a stream: the
// same text, at a fraction of the cost when a line collides with hundreds of threats.
std::string describe(const Violation& v, const Scenario& s) {
  std::string m;
  const auto put = [&m](const auto&... parts) {
    const auto one = [&m](const auto& part) {
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(part)>>) {
        append_number(m, part);
      } else {
        m += part;
      }
    };
    (one(parts), ...);
  };
  const auto at = [&] { put("(", v.where.x(), ", ", v.where.y(), ", ", v.where.z(), ")"); };
  switch (v.kind) {
    case ViolationKind::outside_bounds:
      put(v.count, " waypoint(s) outside the bounds box, first waypoint ", v.segment_or_waypoint,
          " at ");
      at();
      break;
    case ViolationKind::altitude_band:
      put(v.count, " waypoint(s) outside altitude [", s.altitude.min, ", ", s.altitude.max,
          "], first waypoint ", v.segment_or_waypoint, " at ");
      at();
      put(", worst by ", v.worst, " m");
      break;
    case ViolationKind::threat_collision:
      put(v.count, " check node(s) within the hard radius (", s.zones[*v.threat].radii.hard,
          " m) of threats[", *v.threat, "], first on segment ", v.segment_or_waypoint, " at ");
      at();
      put(", deepest ", v.worst, " m inside");
      break;
    case ViolationKind::terrain_collision:
      put(v.count, " check node(s) below terrain + safe radius (", s.uav.safe_radius,
          " m), first on segment ", v.segment_or_waypoint, " at ");
      at();
      put(", deepest ", v.worst, " m");
      break;
  }
  return m;
}

void check_waypoints(const Scenario& s, const Waypoints& path, std::vector<Violation>& out) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Vec3& p = path[i];
    if (!s.bounds.contains(p)) {
      double depth = std::max((s.bounds.min - p).cwiseMax(p - s.bounds.max).maxCoeff(), 0.0);
      note(out, ViolationKind::outside_bounds, std::nullopt, i, p, depth);
    }
    const double alt = s.altitude_of(p);  // eq. 4: h_min <= z <= h_max
    if (alt < s.altitude.min || alt > s.altitude.max) {
      double depth = std::max(s.altitude.min - alt, alt - s.altitude.max);
      note(out, ViolationKind::altitude_band, std::nullopt, i, p, depth);
    }
  }
}

// Where the minimum clearance search starts on a segment while no clearance is known yet, m.
constexpr double kFirstClearanceReach = 100;

// Threat collisions (eq. 7's l_k <= R) and the minimum clearance l_k - R_hard over all nodes.
// A (segment, threat) pair is skipped when it can neither collide nor lower the minimum found so
// far; the index leaves out the threats farther than that minimum (threat_index.hpp), which the
// plain loop would skip too. Until a clearance is known the reach grows until one is found or
// every threat is in; a wider pass takes no notes, since the pairs that collide were all in the
// first.
double check_threats(const Scenario& s, const Waypoints& path, std::vector<Violation>& out) {
  double min_clearance = kInfinity;
  thread_local std::vector<std::size_t> near;
  thread_local SegmentScan scan;
  // slot[o]: 1 + the place of threat o's collision entry in `out`, 0 for none yet (reset below).
  thread_local std::vector<std::size_t> slot;
  slot.resize(std::max(slot.size(), s.zones.size()), 0);
  struct Reset {  // leaves slot all 0 however the check ends
    std::vector<Violation>& out;
    ~Reset() {
      for (const Violation& v : out) {
        if (v.kind == ViolationKind::threat_collision) slot[*v.threat] = 0;
      }
    }
  } reset{out};
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const SegmentNodes seg(path[j], path[j + 1], s.evaluation.threat_step);
    const SegmentBox box(path[j], path[j + 1]);
    bool scanned = false;  // the segment's nodes computed (once, for all its zones)
    double reach = min_clearance < kInfinity ? std::max(min_clearance, 0.0) : kFirstClearanceReach;
    for (bool first = true;; first = false) {
      // Skip a pair that can neither collide nor lower the minimum: tested once on the index's
      // answer with the minimum as it stands, then again as the minimum falls.
      const auto bound_of = [&](std::size_t o) {
        return segment_distance_lower_bound(s.zones[o], path[j], path[j + 1]) -
               s.zones[o].radii.hard;
      };
      const auto useful = [&](double bound) { return !(bound > 0 && bound >= min_clearance); };
      // Surely useless: l - R_hard > 0 and >= the minimum for every node.
      const auto surely_useless = [&](std::size_t o) {
        const double beyond = s.zones[o].radii.hard + std::max(min_clearance, 0.0);
        return surely_beyond(s.zones[o], box, beyond + 1e-9 * std::fabs(beyond));
      };
      const std::size_t answered = threats_near_kept(
          s, path[j], path[j + 1], reach, near,
          [&](std::size_t o) { return !surely_useless(o) && useful(bound_of(o)); });
      for (const std::size_t o : near) {
        const auto& zone = s.zones[o];
        const double hard = zone.radii.hard;
        if (!useful(bound_of(o))) continue;
        if (!scanned) scan.reset(seg);
        scanned = true;
        // The minimum is the same whichever node comes first: the one nearest the zone, measured
        // first, bounds it, and only nodes within hard + that bound can lower it or collide
        // (l <= R_hard, eq. 7); those are visited in node order, so the notes are the same too.
        min_clearance =
            std::min(min_clearance, scan.distance(zone, nearest_node(zone, seg)) - hard);
        const NodeRange range = nodes_within(zone, seg, hard + std::max(min_clearance, 0.0));
        scan.for_each_distance(zone, range, [&](std::size_t k, double l) {
          min_clearance = std::min(min_clearance, l - hard);
          if (first && l <= hard) {
            note_collision(out, slot, o, j, scan.node(k), hard - l);
          }
        });
      }
      if (min_clearance <= reach) break;
      // Every threat in? The unordered answer may count one twice: ask again in order (rare:
      // only while no clearance is known).
      if (answered >= s.zones.size()) {
        threats_near(s, path[j], path[j + 1], reach, near);
        if (near.size() == s.zones.size()) break;
      }
      reach *= 4;
    }
  }
  return min_clearance;
}

// Scans one segment's check nodes against the terrain; returns the lowest height above ground.
double scan_terrain(const Scenario& s, const Waypoints& path, std::size_t j,
                    std::vector<Violation>* out) {
  const HeightField& ground = *s.terrain;
  const SegmentNodes seg(path[j], path[j + 1], s.evaluation.threat_step);
  double lowest = kInfinity;
  for (std::size_t k = 0; k <= seg.m; ++k) {
    const Vec3 d = seg.node(k);
    const double clearance = d.z() - ground.height(d.x(), d.y());
    lowest = std::min(lowest, clearance);
    if (out && clearance < s.uav.safe_radius) {
      note(*out, ViolationKind::terrain_collision, std::nullopt, j, d,
           s.uav.safe_radius - clearance);
    }
  }
  return lowest;
}

// Terrain collisions ([decision] a node below terrain + R_u) and the minimum height above ground.
// Exact, but most segments fly far above the ground: each gets a lower bound of its clearance
// from the terrain's block maxima; those that may collide are scanned in path order (so the
// first offender is the first along the path), the rest lowest bound first until no remaining
// bound can lower the minimum.
double check_terrain(const Scenario& s, const Waypoints& path, std::vector<Violation>& out) {
  if (!s.terrain) return std::numeric_limits<double>::quiet_NaN();
  const HeightField& ground = *s.terrain;
  thread_local std::vector<std::pair<double, std::size_t>> deferred;
  deferred.clear();
  double min_clearance = kInfinity;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const Vec3 &a = path[j], &b = path[j + 1];
    const double top = ground.max_height_in(std::min(a.x(), b.x()), std::max(a.x(), b.x()),
                                            std::min(a.y(), b.y()), std::max(a.y(), b.y()));
    const double bound = std::min(a.z(), b.z()) - top;
    if (bound < s.uav.safe_radius) {
      min_clearance = std::min(min_clearance, scan_terrain(s, path, j, &out));
    } else {
      deferred.emplace_back(bound, j);
    }
  }
  std::sort(deferred.begin(), deferred.end());
  for (const auto& [bound, j] : deferred) {
    if (bound >= min_clearance) break;
    min_clearance = std::min(min_clearance, scan_terrain(s, path, j, nullptr));
  }
  return min_clearance;
}

// The largest yaw and pitch (steepest |dz| / h, found by comparison so that one arctan is taken).
void max_angles(const Waypoints& path, double& yaw, double& pitch) {
  yaw = 0;
  for (std::size_t j = 1; j + 1 < path.size(); ++j) yaw = std::max(yaw, yaw_angle(path, j));
  double best_rise = 0, best_run = 1;  // the steepest leg so far as rise / run
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const Vec3 d = path[j + 1] - path[j];
    const double rise = std::fabs(d.z()), run = std::hypot(d.x(), d.y());
    if (rise * best_run > best_rise * run) {
      best_rise = rise;
      best_run = run;
    }
  }
  pitch = std::atan2(best_rise, best_run);
}

}  // namespace

const char* to_string(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::outside_bounds:
      return "outside_bounds";
    case ViolationKind::altitude_band:
      return "altitude_band";
    case ViolationKind::threat_collision:
      return "threat_collision";
    case ViolationKind::terrain_collision:
      return "terrain_collision";
  }
  return "unknown";
}

SafetyReport assess_safety(const Scenario& s, const Waypoints& path, bool with_messages) {
  SafetyReport r;
  check_waypoints(s, path, r.violations);
  r.min_threat_clearance = check_threats(s, path, r.violations);
  r.min_terrain_clearance = check_terrain(s, path, r.violations);
  if (with_messages) {
    for (auto& v : r.violations) v.message = describe(v, s);
  }
  r.feasible = r.violations.empty();

  constexpr double kToDeg = 180.0 / std::numbers::pi;
  double max_yaw = 0, max_pitch = 0;
  max_angles(path, max_yaw, max_pitch);
  r.max_yaw_deg = max_yaw * kToDeg;
  r.max_pitch_deg = max_pitch * kToDeg;
  constexpr double kTolerance = 1e-9;  // degrees; a path exactly at its limit is within it
  r.within_maneuver_limits = r.max_yaw_deg <= s.uav.max_yaw_deg + kTolerance &&
                             r.max_pitch_deg <= s.uav.max_pitch_deg + kTolerance;
  return r;
}

}  // namespace sprout
