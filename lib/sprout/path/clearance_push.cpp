#include "sprout/path/clearance_push.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "sprout/scenario/threat_index.hpp"

namespace sprout {

namespace {

// How far the pushes of one point may carry it before the threats near where it started no
// longer hold all that can push it, m.
constexpr double kPushReach = 50;

// Whether zone.distance(p) is surely >= wanted (or the zone does not measure p), by squares and
// with a pad far beyond round-off: most zones of a pass over every zone are far, and this spares
// them the root.
bool surely_clear(const ThreatZone& zone, const Vec3& p, double wanted) {
  const double dx = p.x() - zone.center.x(), dy = p.y() - zone.center.y();
  const double dz = zone.shape == ThreatShape::cylinder ? 0.0 : p.z() - zone.center.z();
  const double scale = std::fabs(p.x()) + std::fabs(p.y()) + std::fabs(p.z()) +
                       std::fabs(zone.center.x()) + std::fabs(zone.center.y()) +
                       std::fabs(zone.center.z());
  const double wide = wanted + 1e-9 * (std::fabs(wanted) + scale) + 1e-6;
  return dx * dx + dy * dy + dz * dz > wide * wide && std::isfinite(scale) && wanted > 0;
}

// Pushes p out of the zones in `order`, in that order; returns how far it went in all.
double push_out(const Scenario& scenario, const std::vector<std::size_t>& order, double margin,
                Vec3& p) {
  double moved = 0;
  for (const std::size_t o : order) {
    const ThreatZone& zone = scenario.zones[o];
    double l = 0;
    const double wanted = zone.radii.hard + margin;
    if (surely_clear(zone, p, wanted)) continue;
    if (!zone.distance(p, l) || l >= wanted || l <= 0) continue;
    Vec3 out = p - zone.center;
    if (zone.shape == ThreatShape::cylinder) out.z() = 0;
    const Vec3 step = out * (wanted / l - 1);
    p += step;
    moved += step.norm();
  }
  return moved;
}

// Whether zone o may push a point that starts at `start` and has moved at most kPushReach: its
// hard radius + margin reaches within kPushReach of start horizontally (every l a zone measures,
// a sphere's 3-D one too, is at least the horizontal one), with a pad far beyond round-off.
bool may_push(const ThreatZone& zone, const Vec3& start, double margin) {
  const double dx = start.x() - zone.center.x(), dy = start.y() - zone.center.y();
  const double r = zone.radii.hard + margin + kPushReach;
  const double wide = r +
                      1e-9 * (std::fabs(r) + std::fabs(start.x()) + std::fabs(start.y()) +
                              std::fabs(zone.center.x()) + std::fabs(zone.center.y())) +
                      1e-6;
  return !(dx * dx + dy * dy >= wide * wide);  // NaN: kept
}

}  // namespace

// Each push moves the point, so a later zone may reach it where it now is: the zones near its
// start widened by kPushReach (threat_index.hpp) hold every push as long as the pushes carry it
// less far than that; a point pushed farther is pushed again against every zone. Of the zones the
// index gives, only those that may_push() are kept, and only they are sorted into the scenario's
// order (when the index answered; without it, every zone in order): while the point has moved at
// most kPushReach the others cannot push it, and once it has moved farther it is pushed again
// against every zone anyway, so the points are the same.
Waypoints push_clear(const Scenario& scenario, Waypoints points, double margin) {
  thread_local std::vector<std::size_t> near, every;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    Vec3& p = points[i];
    const Vec3 start = p;
    threats_near(scenario, start, start, std::max(margin, 0.0) + kPushReach, near,
                 /*ordered=*/false);
    // Every zone (no index): no second pass, so a far zone may push a point that went far.
    const bool partial = near.size() < scenario.zones.size();
    if (partial) {
      near.erase(std::remove_if(
                     near.begin(), near.end(),
                     [&](std::size_t o) { return !may_push(scenario.zones[o], start, margin); }),
                 near.end());
    }
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    if (push_out(scenario, near, margin, p) > kPushReach && partial) {
      p = start;
      every.resize(scenario.zones.size());
      std::iota(every.begin(), every.end(), std::size_t{0});
      push_out(scenario, every, margin, p);
    }
    if (scenario.terrain) {
      const double floor = scenario.ground(p.x(), p.y()) + scenario.uav.safe_radius + margin;
      if (p.z() < floor) p.z() = floor;
    }
  }
  return points;
}

}  // namespace sprout
