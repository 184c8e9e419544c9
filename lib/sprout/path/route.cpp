#include "sprout/path/route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sprout {
namespace {

// Below this winding (radians) a path has no side: the threat's centre lies on the start-target
// line beyond its ends. Any real winding is a multiple of 2*pi away from it or a clear angle.
constexpr double kNoSide = 1e-6;

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The signed angle from a to b, both seen from the threat's centre.
double turn(const Vec2& a, const Vec2& b) {
  return std::atan2(cross(a, b), a.dot(b));
}

char side(double winding) {
  if (std::fabs(winding) < kNoSide) return '-';
  // Winding counter-clockwise leaves the centre on the path's left: the path passes to its right.
  return winding > 0 ? 'R' : 'L';
}

char vertical(const ThreatZone& zone, double z) {
  if (zone.shape == ThreatShape::sphere) return z > zone.center.z() ? 'O' : 'U';
  if (z > zone.z_max) return 'O';
  if (z < zone.z_min) return 'U';
  return 'X';  // through the cylinder: only an infeasible path does that
}

struct PlanBox {
  Vec2 min, max;
  bool near(const Vec2& c, double margin) const {
    return c.x() >= min.x() - margin && c.x() <= max.x() + margin && c.y() >= min.y() - margin &&
           c.y() <= max.y() + margin;
  }
};

char symbol_for(const ThreatZone& zone, const Waypoints& path, const PlanBox& box) {
  const Vec2 c = zone.center.head<2>();
  const double footprint = zone.radii.hard;
  if (!box.near(c, footprint)) {
    // The closed loop "path, then the straight line back" lies inside the box and cannot wind
    // around a point outside it: the path winds exactly as the straight line does.
    return side(turn(path.front().head<2>() - c, path.back().head<2>() - c));
  }
  double winding = 0;
  double closest = std::numeric_limits<double>::infinity();
  double z_at_closest = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const Vec2 a = path[j].head<2>() - c, b = path[j + 1].head<2>() - c;
    winding += turn(a, b);
    const Vec2 d = b - a;
    const double dd = d.squaredNorm();
    const double t = dd > 0 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
    const double distance = (a + t * d).norm();
    if (distance < closest) {
      closest = distance;
      z_at_closest = path[j].z() + t * (path[j + 1].z() - path[j].z());
    }
  }
  if (closest < footprint) return vertical(zone, z_at_closest);
  return side(winding);
}

}  // namespace

std::string route_of(const Scenario& scenario, const Waypoints& path) {
  std::string route(scenario.zones.size(), '-');
  if (path.size() < 2) return route;
  PlanBox box{path.front().head<2>(), path.front().head<2>()};
  for (const Vec3& p : path) {
    box.min = box.min.cwiseMin(p.head<2>());
    box.max = box.max.cwiseMax(p.head<2>());
  }
  for (std::size_t o = 0; o < scenario.zones.size(); ++o) {
    route[o] = symbol_for(scenario.zones[o], path, box);
  }
  return route;
}

}  // namespace sprout
