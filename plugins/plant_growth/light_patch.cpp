#include "plant_growth/light_patch.hpp"

namespace sprout::plant_growth {

std::optional<Vec3> draw_light_patch(const Scenario& s, double length_bound,
                                     const std::function<bool(const Vec3&)>& may_stand, Rng& rng) {
  const Vec3& lo = s.bounds.min;
  const Vec3& hi = s.bounds.max;
  for (int attempt = 0; attempt < kLightPatchTries; ++attempt) {
    const double x = rng.uniform(lo.x(), hi.x());
    const double y = rng.uniform(lo.y(), hi.y());
    // The altitude is drawn inside the band, so that a narrow band over a tall box is not
    // mostly missed; the box then clips it.
    const double band = rng.uniform(s.altitude.min, s.altitude.max);
    const double z =
        s.altitude.reference == AltitudeReference::terrain ? s.ground(x, y) + band : band;
    if (z < lo.z() || z > hi.z()) continue;
    const Vec3 p(x, y, z);
    if (!((p - s.start).norm() + (s.target - p).norm() < length_bound)) continue;
    if (may_stand(p)) return p;
  }
  return std::nullopt;
}

}  // namespace sprout::plant_growth
