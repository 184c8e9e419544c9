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

// The winding number around c of the closed loop through the path's waypoints (the last back to
// the first), by signed crossings of the ray from c along +x; counter-clockwise loops count
// positive. Exact when no edge comes near c: the side tests' cross products are then far from 0.
int winding_number(const Waypoints& path, const Vec2& c) {
  int loops = 0;
  const std::size_t n = path.size();
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 a = path[j].head<2>() - c, b = path[(j + 1) % n].head<2>() - c;
    if (a.y() <= 0) {
      if (b.y() > 0 && cross(b - a, -a) > 0) ++loops;  // upward, c on its left
    } else if (b.y() <= 0 && cross(b - a, -a) < 0) {
      --loops;  // downward, c on its right
    }
  }
  return loops;
}

// The plan-view distance from the origin to the segment a -> b (both relative to it).
double plan_distance(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

char symbol_for(const ThreatZone& zone, const Waypoints& path, const PlanBox& box) {
  const Vec2 c = zone.center.head<2>();
  const double footprint = zone.radii.hard;
  const Vec2 first = path.front().head<2>() - c, last = path.back().head<2>() - c;
  const double line = turn(first, last);
  if (!box.near(c, footprint)) {
    // The closed loop "path, then the straight line back" lies inside the box and cannot wind
    // around a point outside it: the path winds exactly as the straight line does.
    return side(line);
  }
  double closest = std::numeric_limits<double>::infinity();
  double z_at_closest = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const Vec2 a = path[j].head<2>() - c, b = path[j + 1].head<2>() - c;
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
  // The path's winding angle is the sum of the angles its segments sweep around c; with the
  // straight line back it closes a loop of winding 2 pi k, so it is 2 pi k + `line`. Counting k
  // by crossings spares an arctangent per segment. The sum decides where the two could differ:
  // c within the footprint of the line back (the crossings' side tests grow uncertain there, and
  // `line` nears +-pi), or `line` at the edge of kNoSide.
  const bool settled =
      plan_distance(last, first) >= footprint && std::fabs(std::fabs(line) - kNoSide) > 1e-9;
  if (settled) {
    const int loops = winding_number(path, c);
    if (loops != 0) return loops > 0 ? 'R' : 'L';  // |2 pi k + line| >= pi: k decides
    return side(line);
  }
  double winding = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    winding += turn(path[j].head<2>() - c, path[j + 1].head<2>() - c);
  }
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
