#include "sprout/mission/path_thinning.hpp"

#include <algorithm>
#include <cmath>

#include "sprout/base/input_error.hpp"

namespace sprout {
namespace {

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// The dropped waypoint of leg (first, last) farthest from it, or `last` when there is none.
std::size_t farthest_between(const Waypoints& path, std::size_t first, std::size_t last,
                             double* distance) {
  std::size_t best = last;
  double best_distance = -1;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = distance_to_segment(path[i], path[first], path[last]);
    if (d > best_distance) {
      best_distance = d;
      best = i;
    }
  }
  if (distance) *distance = best_distance;
  return best;
}

// Iterative Douglas-Peucker (no recursion depth to worry about on long paths).
std::vector<bool> douglas_peucker(const Waypoints& path, double tolerance) {
  std::vector<bool> keep(path.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> legs = {{0, path.size() - 1}};
  while (!legs.empty()) {
    const auto [first, last] = legs.back();
    legs.pop_back();
    double distance = 0;
    const std::size_t split = farthest_between(path, first, last, &distance);
    if (split == last || distance <= tolerance) continue;
    keep[split] = true;
    legs.push_back({first, split});
    legs.push_back({split, last});
  }
  return keep;
}

// The leg (index into the kept points) of a violation's first offender: check-node offenders
// name their segment. Waypoint offenders (box, altitude band) are kept points, which the input
// has too, so they never start a restore (see same_kinds).
std::size_t offending_leg(const Violation& v, std::size_t legs) {
  return std::min(v.segment_or_waypoint, legs - 1);
}

// True when every violation of the thinned path is one the input path already has.
bool same_kinds(const SafetyReport& thinned, const SafetyReport& input) {
  for (const auto& v : thinned.violations) {
    const bool in_input =
        std::any_of(input.violations.begin(), input.violations.end(),
                    [&](const Violation& w) { return w.kind == v.kind && w.threat == v.threat; });
    if (!in_input) return false;
  }
  return true;
}

// Puts back the farthest dropped waypoint of the leg from kept[leg] to kept[leg + 1]; false when
// the leg has none.
bool restore_farthest(const Waypoints& path, const std::vector<std::size_t>& kept, std::size_t leg,
                      std::vector<bool>& keep) {
  const std::size_t i = farthest_between(path, kept[leg], kept[leg + 1], nullptr);
  if (i == kept[leg + 1] || keep[i]) return false;
  keep[i] = true;
  return true;
}

}  // namespace

ThinnedPath thin_path(const Scenario& scenario, const Waypoints& path, double tolerance,
                      std::optional<double> min_clearance) {
  if (!(tolerance >= 0) || !std::isfinite(tolerance)) {
    throw InputError("thin", "must be a finite distance >= 0 m");
  }
  if (path.size() < 2) throw InputError("path", "needs at least 2 waypoints to thin");
  const SafetyReport input_safety = assess_safety(scenario, path, false);
  std::vector<bool> keep = douglas_peucker(path, tolerance);

  ThinnedPath out;
  for (;;) {
    out.points.clear();
    out.kept.clear();
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (!keep[i]) continue;
      out.points.push_back(path[i]);
      out.kept.push_back(i);
    }
    out.safety = assess_safety(scenario, out.points);
    out.legs = leg_clearances(scenario, out.points);
    bool restored = false;
    if (!out.safety.feasible && !same_kinds(out.safety, input_safety)) {
      // Put back one dropped waypoint per offending leg, then check again.
      for (const auto& v : out.safety.violations) {
        if (restore_farthest(path, out.kept, offending_leg(v, out.kept.size() - 1), keep)) {
          ++out.restored;
          restored = true;
        }
      }
      if (restored) continue;
      break;  // cannot happen while a leg has dropped points; kept as a guard
    }
    if (min_clearance) {
      for (std::size_t leg = 0; leg < out.legs.size(); ++leg) {
        if (out.legs[leg].metres >= *min_clearance) continue;
        if (restore_farthest(path, out.kept, leg, keep)) {
          ++out.restored_for_clearance;
          restored = true;
        }
      }
    }
    if (!restored) break;
  }
  return out;
}

}  // namespace sprout
