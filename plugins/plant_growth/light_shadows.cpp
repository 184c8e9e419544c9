// The light field's shadows (eq. 14): which zones may shadow a bud's cubes from the target, and
// whether one cube is shadowed.
#include <algorithm>
#include <cstddef>

#include "plant_growth/light_field.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout::plant_growth {
namespace {

// The stretch of the line of sight next to the target whose zones are asked first, in search
// radii. Measured (callgrind, `sprout plan` on the 1 km scaling map at 10 000 threats, one
// thread, 2026-12-18): 63.7 billion instructions at 1, 59.8 at 2, 58.7 at 4 (65.5 without);
// within 0.4 % of one another at 1000 threats on the 1 km and 20 km maps.
constexpr double kNearTargetRadii = 4;

// Whether `zone`, solid out to r, blocks the line of sight to the target t of every cube centre
// within d of the bud b. The line from a cube x = b + o (|o| <= d) to t passes, at the parameter s
// where the line b -> t comes nearest the centre, within (1 - s) |o| of that point: so when that
// nearest distance plus (1 - s) d stays below r, with room for round-off, the exact test
// (ObstacleModel::occludes) finds every cube shadowed, and need not be asked per cube.
// A cylinder's exact test first clips each line to [z_min, z_max], then measures in plan view:
// when every cube and the target lie inside that band, nothing is clipped, and the same bound
// holds for the lines' plan views (|o| in plan view is at most |o|).
bool shadows_every_cube(const ThreatZone& zone, double r, const Vec3& b, const Vec3& t, double d) {
  Vec3 g = t - b, w = zone.center - b;
  const double room = 1e-6 + 1e-9 * (g.norm() + d + r + w.norm());
  if (zone.shape == ThreatShape::cylinder) {
    const double low = std::min(b.z() - d, t.z()), high = std::max(b.z() + d, t.z());
    if (!(zone.z_min + room <= low && high + room <= zone.z_max)) return false;
    g.z() = 0;
    w.z() = 0;
  }
  const double gg = g.squaredNorm();
  const double s = gg > 0 ? std::clamp(w.dot(g) / gg, 0.0, 1.0) : 0.0;
  const double reach = (w - s * g).norm() + (1 - s) * d;
  return reach + room <= r;
}

}  // namespace

bool LightField::shadowed(const Vec3& centre) const {
  const Vec3& target = model_->scenario().target;
  for (std::size_t o : shadow_zones_) {
    if (model_->occludes(o, centre, target)) return true;
  }
  return false;
}

// One zone the sight index answers for this bud: false (the pass ends) when it shadows every cube.
bool LightField::sort_shadow(std::size_t o) {
  const ThreatZone& zone = model_->scenario().zones[o];
  const Vec3& target = model_->scenario().target;
  const double r = model_->radius(o);
  if (segment_distance_lower_bound(zone, bud_, target) - radius_ > r) return true;
  if (shadows_every_cube(zone, r, bud_, target, radius_)) {
    all_shadowed_ = true;
    last_shadower_ = o;
    shadow_zones_.clear();
    return false;
  }
  shadow_zones_.push_back(o);
  return true;
}

void LightField::cast_shadows(const Vec3& bud) {
  const Scenario& s = model_->scenario();
  const Vec3& target = s.target;
  shadow_zones_.clear();
  // The zone that shadowed every cube of the last bud most often shadows this one's too (buds
  // grow a step apart, toward the same target): asked first, it spares the query.
  all_shadowed_ = last_shadower_ < s.zones.size() &&
                  shadows_every_cube(s.zones[last_shadower_], model_->radius(last_shadower_), bud,
                                     target, radius_);
  if (!all_shadowed_) {
    // A zone that shadows every cube lies within its radius of the line of sight, less how far
    // the cubes' lines stray from it there, which shrinks toward the target: in a dense scene the
    // zones near the target most often hold one, and asked first they spare the walk along the
    // whole line (in the tree's order, it meets them late). The walk then passes over the zones
    // already sorted. The visits capture one pointer, which std::function keeps without
    // allocating.
    const auto visit = [this](std::size_t o) {
      if (zone_stamp_[o] == stamp_) return true;
      zone_stamp_[o] = stamp_;
      return sort_shadow(o);
    };
    const double length = (target - bud).norm();
    const double near_target = kNearTargetRadii * radius_;
    if (length > 2 * near_target) {
      lookup_->sight.along(target - (near_target / length) * (target - bud), target, visit);
    }
    if (!all_shadowed_) lookup_->sight.along(bud, target, visit);
  }
}

}  // namespace sprout::plant_growth
