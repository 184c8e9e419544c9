#pragma once
// Threats: spheres (the paper's obstacles) or vertical cylinders (an extension), with the radii
// derived from the UAV (cost-model §2, paper eqs. 18-19).
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "sprout/base/types.hpp"

namespace sprout {

enum class ThreatShape { sphere, cylinder };

// A threat as the user writes it.
struct Threat {
  ThreatShape shape = ThreatShape::sphere;
  Vec3 center = Vec3::Zero();                               // a cylinder uses x and y only
  double radius = 0;                                        // obstacle radius R_o
  double z_min = -std::numeric_limits<double>::infinity();  // cylinder only
  double z_max = std::numeric_limits<double>::infinity();   // cylinder only
  std::optional<double> hard_radius;                        // overrides the derived R_hard
  std::optional<double> danger_radius;                      // overrides the derived L
};

// Radii derived from a threat and the UAV (cost-model §2).
struct ThreatRadii {
  double expansion;  // r, eq. 18
  double sphere;     // R = R_o + r  [decision: the paper prints R_u + r]
  double hard;       // R_hard = max(R, R_o + R_u): a check node at l <= R_hard collides
  double danger;     // L = max(3 (R_o + v |R_o - R_u| / (R_o + R_u)), R_hard), eq. 19 / eq. 7
};
ThreatRadii derive_radii(const Threat& threat, double uav_speed, double uav_safe_radius);

// A threat ready for evaluation: its geometry and derived radii.
struct ThreatZone {
  ThreatShape shape;
  Vec3 center;
  double z_min, z_max;
  double obstacle_radius;
  ThreatRadii radii;

  // The distance l that the cost model uses for point p: Euclidean for a sphere, horizontal to
  // the axis for a cylinder. A cylinder ignores points whose z is outside [z_min, z_max]: then
  // this returns false and the point neither collides nor pays threat cost.
  bool distance(const Vec3& p, double& l) const {
    if (shape == ThreatShape::sphere) {
      l = (p - center).norm();
      return true;
    }
    if (p.z() < z_min || p.z() > z_max) return false;
    l = std::hypot(p.x() - center.x(), p.y() - center.y());
    return true;
  }
};
// The four spheres of the paper's Table 1, the default threats (cost-model §1).
std::vector<Threat> paper_threats();

ThreatZone make_zone(const Threat& threat, double uav_speed, double uav_safe_radius);

}  // namespace sprout
