#include "plant_growth/avoidance_cone.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sprout/scenario/threat_index.hpp"

namespace sprout::plant_growth {
namespace {

// Below this sine the direction is taken as aimed straight at the centre (no plane to turn in).
constexpr double kStraightSine = 1e-9;

// A unit vector perpendicular to the unit vector u, in a direction drawn from rng.
Vec3 random_perpendicular(const Vec3& u, Rng& rng) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const Vec3 g(rng.normal(), rng.normal(), rng.normal());
    const Vec3 p = g - g.dot(u) * u;
    if (p.norm() > 1e-6) return p.normalized();
  }
  return u.unitOrthogonal();  // eight degenerate normal draws in a row: practically never
}

// Sign (+1 or -1) of the turn from the horizontal axis toward the horizontal vector h, drawn
// from rng when h is (nearly) on the axis line.
double side_of(const Vec3& axis, const Vec3& h, Rng& rng) {
  const double norm = std::hypot(h.x(), h.y());
  const double cross = norm > 0 ? (axis.x() * h.y() - axis.y() * h.x()) / norm : 0.0;
  if (std::fabs(cross) > kStraightSine) return cross > 0 ? 1.0 : -1.0;
  return rng.uniform() < 0.5 ? 1.0 : -1.0;
}

// Only a zone whose danger radius holds the bud counts; in threat order, as ties go to the first.
template <class Zones>
std::optional<AvoidanceCone> nearest_among(const ObstacleModel& model, const Vec3& bud,
                                           const Zones& near) {
  const auto& zones = model.scenario().zones;
  std::optional<AvoidanceCone> best;
  double best_gap = std::numeric_limits<double>::infinity();
  for (const std::size_t o : near) {
    const ThreatZone& zone = zones[o];
    double l = 0;
    if (!zone.distance(bud, l) || l > zone.radii.danger) continue;  // eq. 19: |L_uo| <= L_safe
    const double r = model.radius(o);
    if (l - r >= best_gap) continue;  // §III-C: the nearest obstacle has priority
    Vec3 axis = zone.center - bud;
    const bool horizontal = zone.shape == ThreatShape::cylinder;
    if (horizontal) axis.z() = 0;
    if (axis.norm() <= 0) continue;  // on the centre: no axis (a grown node never is)
    best_gap = l - r;
    best = AvoidanceCone{o, axis.normalized(), std::asin(std::min(1.0, r / l)), horizontal};
  }
  return best;
}

}  // namespace

std::optional<AvoidanceCone> nearest_cone(const ObstacleModel& model, const Vec3& bud) {
  thread_local std::vector<std::size_t> near;
  threats_near(model.scenario(), bud, bud, 0.0, near);
  return nearest_among(model, bud, near);
}

std::optional<AvoidanceCone> nearest_cone(const ObstacleModel& model, const Vec3& bud,
                                          std::span<const std::uint32_t> candidates) {
  return nearest_among(model, bud, candidates);
}

double cone_angle(const AvoidanceCone& cone, const Vec3& direction) {
  Vec3 d = direction;
  if (cone.horizontal) d.z() = 0;
  const double norm = d.norm();
  if (!(norm > 0)) return std::numbers::pi;
  return std::acos(std::clamp(d.dot(cone.axis) / norm, -1.0, 1.0));  // eq. 21
}

Vec3 steer_out_of_cone(const AvoidanceCone& cone, const Vec3& direction, const Vec3& toward,
                       Rng& rng, double margin) {
  if (cone_angle(cone, direction) >= cone.half_angle) return direction;  // outside: eq. 28 holds
  const double angle = std::min(cone.half_angle + margin, std::numbers::pi);
  const Vec3& u = cone.axis;
  if (cone.horizontal) {
    // Turn the horizontal part about the vertical, keep the climb: only the horizontal distance
    // to a cylinder's axis matters.
    const double h = std::hypot(direction.x(), direction.y());
    const double lean = (u.x() * direction.y() - u.y() * direction.x()) / h;
    const double side =
        std::fabs(lean) > kStraightSine ? (lean > 0 ? 1.0 : -1.0) : side_of(u, toward, rng);
    const double c = std::cos(angle), s = side * std::sin(angle);
    const Vec3 turned(h * (c * u.x() - s * u.y()), h * (s * u.x() + c * u.y()), direction.z());
    return turned.normalized();
  }
  // The plane of the axis and the direction: w is the unit vector in it perpendicular to the axis
  // on the direction's side; the critical direction is cos(a) u + sin(a) w (E or F of Fig. 3).
  const Vec3 v = direction.normalized();
  Vec3 p = v - v.dot(u) * u;
  if (p.norm() <= kStraightSine) {
    p = toward - toward.dot(u) * u;
    if (p.norm() <= kStraightSine * std::max(1.0, toward.norm())) p = random_perpendicular(u, rng);
  }
  const Vec3 w = p.normalized();
  return (std::cos(angle) * u + std::sin(angle) * w).normalized();
}

}  // namespace sprout::plant_growth
