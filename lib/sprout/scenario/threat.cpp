#include "sprout/scenario/threat.hpp"

#include <algorithm>
#include <cmath>

namespace sprout {

ThreatRadii derive_radii(const Threat& threat, double v, double r_u) {
  const double r_o = threat.radius;
  const double ratio = std::fabs(r_o - r_u) / (r_o + r_u);
  ThreatRadii radii{};
  radii.expansion = 2.0 * v * ratio;     // eq. 18: r = 2 |V_u| |R_o - R_u| / (R_o + R_u)
  radii.sphere = r_o + radii.expansion;  // [decision] R = R_o + r, see cost-model §2
  radii.hard = std::max(radii.sphere, r_o + r_u);
  radii.danger = 3.0 * (r_o + v * ratio);  // eq. 19: L_safe, used as L in eq. 7
  if (threat.hard_radius) radii.hard = *threat.hard_radius;
  if (threat.danger_radius) radii.danger = *threat.danger_radius;
  // A danger zone inside the collision radius would price nothing before a crash.
  if (!threat.danger_radius) radii.danger = std::max(radii.danger, radii.hard);
  return radii;
}

std::vector<Threat> paper_threats() {
  auto sphere = [](double x, double y, double z, double r) {
    Threat t;
    t.center = Vec3(x, y, z);
    t.radius = r;
    return t;
  };
  return {sphere(400, 450, 300, 20), sphere(480, 370, 300, 20), sphere(560, 290, 300, 30),
          sphere(300, 300, 300, 30)};
}

ThreatZone make_zone(const Threat& threat, double uav_speed, double uav_safe_radius) {
  return ThreatZone{threat.shape, threat.center, threat.z_min,
                    threat.z_max, threat.radius, derive_radii(threat, uav_speed, uav_safe_radius)};
}

}  // namespace sprout
