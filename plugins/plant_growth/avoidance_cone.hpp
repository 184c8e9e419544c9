#pragma once
// The obstacle avoidance cone of MSPGPP (paper §III-C, eqs. 19-28, Fig. 3): when a bud is within
// L_safe of a threat, the tangents from the bud to the threat (sphere of radius R) bound a cone of
// half-angle alpha_0; a growth direction inside the cone is turned onto its critical direction
// (E or F of Fig. 3) so the bud passes the threat instead of growing into it.
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <optional>
#include <span>

#include "sprout/base/rng.hpp"
#include "sprout/base/types.hpp"
#include "sprout/path/obstacle_model.hpp"

namespace sprout::plant_growth {

// How far beyond the cone's surface a turned direction points: the tangent itself would graze R.
inline constexpr double kConeMarginRad = 2.0 * std::numbers::pi / 180.0;

struct AvoidanceCone {
  std::size_t zone;   // the threat
  Vec3 axis;          // unit vector from the bud toward the threat's centre (L_uo)
  double half_angle;  // alpha_0 of eq. 20, radians
  // A cylinder's cone lives in the horizontal plane: only the horizontal part of a direction can
  // approach its axis, so the axis has z = 0 and angles are measured between horizontal parts.
  bool horizontal;
};

// The cone of the nearest threat (smallest l - R, R the run's obstacle radius) whose distance l
// from the bud is at most its L_safe (eq. 19: radii.danger), with sin(alpha_0) = R / l (eq. 20,
// clamped to 1 inside R). nullopt when no threat is that close.
std::optional<AvoidanceCone> nearest_cone(const ObstacleModel& model, const Vec3& bud);
// The same, among `candidates` (ascending, holding every zone whose danger radius may hold the
// bud: ThreatLookup's danger grid at the bud), which the answer does not depend on.
std::optional<AvoidanceCone> nearest_cone(const ObstacleModel& model, const Vec3& bud,
                                          std::span<const std::uint32_t> candidates);

// The angle alpha between a direction and the cone's axis (eq. 21), radians, in [0, pi]. For a
// horizontal cone, the angle of the direction's horizontal part (pi when it has none: a vertical
// growth does not approach a cylinder).
double cone_angle(const AvoidanceCone& cone, const Vec3& direction);

// Eqs. 22-28: a unit direction with alpha < alpha_0 is turned, within the plane of the axis and
// the direction, to alpha_0 + margin on the side it already leans to; one aimed straight at the
// centre turns toward the side of `toward` (the target, relative to the bud), or to a side drawn
// from rng when `toward` is on the axis too. A direction outside the cone is returned unchanged.
// [decision] The paper solves eqs. 22-24 for the critical unit vector m and keeps the growth
// directions whose angles satisfy eq. 28; the critical direction in the plane of the axis and the
// direction is the nearest such direction, so it changes the growth the least.
Vec3 steer_out_of_cone(const AvoidanceCone& cone, const Vec3& direction, const Vec3& toward,
                       Rng& rng, double margin = kConeMarginRad);

}  // namespace sprout::plant_growth
