#include "plant_growth/light_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sprout/check_nodes.hpp"

namespace sprout::plant_growth {
namespace {

// A cube centre on the target would see infinite light; any positive floor keeps it the
// brightest cube while the sums of eq. 16 stay finite.
constexpr double kMinSquaredDistance = 1e-12;

}  // namespace

LightField::LightField(const ObstacleModel& model, double search_radius, double bond,
                       double shadow_factor, bool danger_shadow)
    : model_(&model),
      radius_(search_radius),
      shadow_factor_(shadow_factor),
      start_norm_((model.scenario().target - model.scenario().start).squaredNorm()) {
  // Eq. 13: i, j, k in [-n, n-1], n = floor(d / bond + 0.5); the cubes whose centre lies in the
  // ball of radius d form the search range.
  const int n = static_cast<int>(std::floor(search_radius / bond + 0.5));
  const double d2 = search_radius * search_radius;
  for (int i = -n; i < n; ++i) {
    for (int j = -n; j < n; ++j) {
      const Column column{(i + 0.5) * bond, (j + 0.5) * bond,
                          static_cast<std::uint32_t>(offsets_.size()), 0};
      for (int k = -n; k < n; ++k) {
        const Vec3 offset(column.dx, column.dy, (k + 0.5) * bond);
        if (offset.squaredNorm() <= d2) offsets_.push_back(offset);
      }
      if (offsets_.size() > column.begin) {
        columns_.push_back(column);
        columns_.back().end = static_cast<std::uint32_t>(offsets_.size());
      }
    }
  }
  light_.assign(offsets_.size(), 0.0);
  near_zones_.reserve(model.scenario().zones.size());
  shadow_zones_.reserve(model.scenario().zones.size());
  danger_zones_.reserve(model.scenario().zones.size());
  danger_shadow_ = danger_shadow;
}

void LightField::keep_brightest(std::uint32_t cube, double light) {
  if (brightest_count_ == kBrightest && light <= brightest_light_[kBrightest - 1]) return;
  std::size_t i = brightest_count_ < kBrightest ? brightest_count_++ : kBrightest - 1;
  // Strictly brighter moves up: among equal lights the earlier (lower index) cube stays first.
  for (; i > 0 && brightest_light_[i - 1] < light; --i) {
    brightest_[i] = brightest_[i - 1];
    brightest_light_[i] = brightest_light_[i - 1];
  }
  brightest_[i] = cube;
  brightest_light_[i] = light;
}

void LightField::illuminate(const Vec3& bud) {
  const Scenario& s = model_->scenario();
  const Vec3& target = s.target;
  bud_ = bud;
  total_ = 0;
  brightest_count_ = 0;

  // Every cube centre lies within radius_ of the bud, and the distance from a threat to the line
  // of sight x -> T moves by at most |x - b| when x moves: a zone farther than radius_ beyond its
  // radius can neither contain nor shadow any cube, and is skipped for the whole field.
  near_zones_.clear();
  shadow_zones_.clear();
  danger_zones_.clear();
  for (std::size_t o = 0; o < s.zones.size(); ++o) {
    const ThreatZone& zone = s.zones[o];
    const double r = model_->radius(o);
    Vec3 w = zone.center - bud;
    if (zone.shape == ThreatShape::cylinder) w.z() = 0;
    if (w.norm() - radius_ <= r) near_zones_.push_back(o);
    if (segment_distance_lower_bound(zone, bud, target) - radius_ <= r) shadow_zones_.push_back(o);
    if (danger_shadow_ && w.norm() - radius_ < zone.radii.danger) danger_zones_.push_back(o);
  }

  const HeightField* ground = s.terrain.get();
  const bool relative = s.altitude.reference == AltitudeReference::terrain;
  // Cubes at or above the terrain's block maximum + R_u cannot touch the ground.
  const double terrain_floor = ground
                                   ? ground->max_height_in(bud.x() - radius_, bud.x() + radius_,
                                                           bud.y() - radius_, bud.y() + radius_) +
                                         s.uav.safe_radius
                                   : -std::numeric_limits<double>::infinity();
  const double reach2 = (target - bud).squaredNorm();  // |T - b|^2, eq. 14's numerator

  for (const Column& column : columns_) {
    const double x = bud.x() + column.dx, y = bud.y() + column.dy;
    if (x < s.bounds.min.x() || x > s.bounds.max.x() || y < s.bounds.min.y() ||
        y > s.bounds.max.y()) {
      std::fill(light_.begin() + column.begin, light_.begin() + column.end, 0.0);
      continue;
    }
    double h = 0;  // terrain under the column, read when first needed
    bool have_h = !ground;
    for (std::uint32_t c = column.begin; c < column.end; ++c) {
      const double z = bud.z() + offsets_[c].z();
      double light = 0;
      const bool low = z < terrain_floor;
      if (!have_h && (relative || low)) {
        h = ground->height(x, y);
        have_h = true;
      }
      const double altitude = relative ? z - h : z;
      const bool standable = z >= s.bounds.min.z() && z <= s.bounds.max.z() &&
                             altitude >= s.altitude.min && altitude <= s.altitude.max &&
                             !(low && z - h < s.uav.safe_radius);
      if (standable) {
        const Vec3 p(x, y, z);
        bool inside = false;
        for (std::size_t o : near_zones_) {
          double l = 0;
          if (s.zones[o].distance(p, l) && l <= model_->radius(o)) {
            inside = true;
            break;
          }
        }
        if (!inside) {
          light = reach2 / std::max((target - p).squaredNorm(), kMinSquaredDistance);
          for (std::size_t o : shadow_zones_) {
            if (model_->occludes(o, p, target)) {
              light *= shadow_factor_;  // one shadow dims once, however many threats cast it
              break;
            }
          }
          for (std::size_t o : danger_zones_) {
            double l = 0;
            if (s.zones[o].distance(p, l) && l < s.zones[o].radii.danger) {
              light *= shadow_factor_;  // inside a danger zone: dimmed once more
              break;
            }
          }
        }
      }
      light_[c] = light;
      if (light > 0) {
        total_ += light;
        keep_brightest(c, light);
      }
    }
  }
  evaluations_ += offsets_.size();
}

std::optional<std::size_t> LightField::draw(Rng& rng) const {
  if (!(total_ > 0)) return std::nullopt;
  const double u = rng.uniform() * total_;
  double sum = 0;
  std::size_t last = 0;
  for (std::size_t c = 0; c < light_.size(); ++c) {
    if (light_[c] <= 0) continue;
    sum += light_[c];
    last = c;
    if (u < sum) return c;
  }
  return last;  // round-off left u at the very end of the wheel
}

std::size_t LightField::draw_among_brightest(std::size_t pool, Rng& rng) const {
  const std::size_t n = std::min(pool, brightest_count_);
  if (n <= 1) return 0;
  double total = 0;
  for (std::size_t r = 0; r < n; ++r) total += brightest_light_[r];
  const double u = rng.uniform() * total;
  double sum = 0;
  for (std::size_t r = 0; r < n; ++r) {
    sum += brightest_light_[r];
    if (u < sum) return r;
  }
  return n - 1;
}

double LightField::bud_light(const Vec3& bud) const {
  const Vec3& target = model_->scenario().target;
  const double light = start_norm_ / std::max((target - bud).squaredNorm(), kMinSquaredDistance);
  return model_->occluded(bud, target) ? light * shadow_factor_ : light;
}

}  // namespace sprout::plant_growth
