#include "plant_growth/light_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "sprout/scenario/threat_index.hpp"

namespace sprout::plant_growth {
namespace {

// A cube centre on the target would see infinite light; any positive floor keeps it the
// brightest cube while the sums of eq. 16 stay finite.
constexpr double kMinSquaredDistance = 1e-12;
// The cell of a lookup the field builds itself: a fifth of the search radius, as the paper's bond
// (10 m) is of its d (50 m).
constexpr double kCubesAcross = 5;
// A partly shadowed bud tests a cube's shadow before its zones when it has at most this many
// shadow zones (an unshadowed cube pays for each), after them otherwise (a cube inside a solid
// zone then pays none). Measured (callgrind, the light field's instructions in `sprout plan` on
// the scaling maps at 1000 threats, 2026-12-18): 5 km / 1 km 2.38 / 6.12 billion at 8, 2.23 /
// 6.21 at 16, 2.18 / 6.84 at 32; shadow first always: 2.18 / 7.48, never: 2.53 / 6.10.
constexpr std::size_t kFewShadows = 16;
}  // namespace

LightField::LightField(const ObstacleModel& model, const CubeLattice& lattice, double shadow_factor,
                       bool danger_shadow)
    : LightField(model, lattice,
                 std::make_shared<const ThreatLookup>(model, lattice.search_radius(),
                                                      lattice.search_radius() / kCubesAcross,
                                                      danger_shadow),
                 shadow_factor, danger_shadow) {}

LightField::LightField(const ObstacleModel& model, const CubeLattice& lattice,
                       const ThreatLookup& lookup, double shadow_factor, bool danger_shadow)
    : LightField(model, lattice, std::shared_ptr<const ThreatLookup>(), shadow_factor,
                 danger_shadow) {
  lookup_ = &lookup;
  per_bud_ = !lookup_->solid.gridded();
}

LightField::LightField(const ObstacleModel& model, const CubeLattice& lattice,
                       std::shared_ptr<const ThreatLookup> own, double shadow_factor,
                       bool danger_shadow)
    : model_(&model),
      lattice_(&lattice),
      radius_(lattice.search_radius()),
      shadow_factor_(shadow_factor),
      start_norm_((model.scenario().target - model.scenario().start).squaredNorm()),
      own_lookup_(std::move(own)),
      lookup_(own_lookup_.get()),
      danger_shadow_(danger_shadow) {
  per_bud_ = !lookup_ || !lookup_->solid.gridded();
  // The lists hold at most every zone: reserved once, so that illuminate() never allocates.
  shadow_zones_.reserve(model.scenario().zones.size());
  near_zones_.reserve(model.scenario().zones.size());
  danger_zones_.reserve(model.scenario().zones.size());
  deferred_.reserve(lattice.size());
  light_.assign(lattice.size(), 0.0);
  column_ground_.assign(lattice.columns(), 0.0);
  column_stamp_.assign(lattice.columns(), 0);
  zone_stamp_.assign(model.scenario().zones.size(), 0);
}

// Brighter first; among equal lights the lower index first, whatever order the cubes come in.
void LightField::keep_brightest(std::uint32_t cube, double light) {
  auto before = [&](double l, std::uint32_t c, std::size_t rank) {
    return l > brightest_light_[rank] || (l == brightest_light_[rank] && c < brightest_[rank]);
  };
  if (brightest_count_ == kBrightest && !before(light, cube, kBrightest - 1)) return;
  std::size_t i = brightest_count_ < kBrightest ? brightest_count_++ : kBrightest - 1;
  for (; i > 0 && before(light, cube, i - 1); --i) {
    brightest_[i] = brightest_[i - 1];
    brightest_light_[i] = brightest_light_[i - 1];
  }
  brightest_[i] = cube;
  brightest_light_[i] = light;
}

// The light of a cube before threats, terrain and danger zones: the unshadowed light.
double LightField::bound(std::size_t cube) const {
  const Vec3 centre = bud_ + lattice_->offset(cube);
  return reach2_ /
         std::max((model_->scenario().target - centre).squaredNorm(), kMinSquaredDistance);
}

double LightField::ground_under(std::size_t cube, const Vec3& centre) {
  const std::uint32_t column = lattice_->column(cube);
  if (column_stamp_[column] != stamp_) {
    column_ground_[column] = model_->scenario().terrain->height(centre.x(), centre.y());
    column_stamp_[column] = stamp_;
  }
  return column_ground_[column];
}

// The checks go cheapest first, and once the light is known to end below `floor` (it only ever
// falls) the rest is skipped: such a cube cannot be among the brightest, and 0 is returned.
double LightField::cube_light(std::size_t cube, double bound, double floor) {
  const Vec3 p = bud_ + lattice_->offset(cube);
  const double light = light_before_shadow(p, bound, floor);
  if (!(light > 0)) return 0;
  return light_after_shadow(cube, p, light, floor, all_shadowed_ || shadowed(p));
}

double LightField::light_before_shadow(const Vec3& p, double bound, double floor) const {
  const Scenario& s = model_->scenario();
  if (p.x() < s.bounds.min.x() || p.x() > s.bounds.max.x() || p.y() < s.bounds.min.y() ||
      p.y() > s.bounds.max.y() || p.z() < s.bounds.min.z() || p.z() > s.bounds.max.z()) {
    return 0;
  }
  const bool relative = s.altitude.reference == AltitudeReference::terrain;
  if (!relative && (p.z() < s.altitude.min || p.z() > s.altitude.max)) return 0;
  // The zones that may hold p, from its cell (threat_lookup.hpp): a superset of the plain loop's.
  const auto& reach = lookup_->reach;
  const auto solid_zones =
      per_bud_ || no_solid_ ? std::span<const std::uint32_t>(near_zones_) : lookup_->solid.at(p);
  for (const std::uint32_t o : solid_zones) {
    if (reach[o].beyond(p, reach[o].solid2)) continue;
    double l = 0;
    if (s.zones[o].distance(p, l) && l <= model_->radius(o)) return 0;
  }
  double light = bound;
  // The first zone in threat order whose danger zone holds p decides the depth: the cell's list
  // is in threat order and holds every such zone.
  const auto danger_zones = !danger_shadow_          ? std::span<const std::uint32_t>()
                            : per_bud_ || no_danger_ ? std::span<const std::uint32_t>(danger_zones_)
                                                     : lookup_->danger->at(p);
  for (const std::uint32_t o : danger_zones) {
    if (reach[o].beyond(p, reach[o].danger2)) continue;
    double l = 0;
    const ThreatRadii& r = s.zones[o].radii;
    if (s.zones[o].distance(p, l) && l < r.danger) {
      // Graded by depth, from 1 at the zone's edge to shadow_factor at the hard radius: a step
      // at the edge would make every cube behind a bud outshine those ahead inside the zone, and
      // buds facing a wall of zones would turn back at its edge until they died.
      const double depth =
          r.danger > r.hard ? std::min(1.0, (r.danger - l) / (r.danger - r.hard)) : 1.0;
      light *= std::pow(shadow_factor_, depth);
      break;
    }
  }
  return light < floor ? 0 : light;
}

double LightField::light_after_shadow(std::size_t cube, const Vec3& p, double light, double floor,
                                      bool shadowed) {
  if (shadowed) light *= shadow_factor_;  // one shadow dims once, however many threats cast it
  if (light < floor) return 0;
  // The terrain last: the bilinear height is the dearest read, and most cubes fly clear of the
  // block maximum under the bud.
  const Scenario& s = model_->scenario();
  const bool relative = s.altitude.reference == AltitudeReference::terrain;
  if (s.terrain && (relative || p.z() < terrain_floor_)) {
    const double h = ground_under(cube, p);
    if (relative && (p.z() - h < s.altitude.min || p.z() - h > s.altitude.max)) return 0;
    if (p.z() - h < s.uav.safe_radius) return 0;
  }
  return light;
}

void LightField::illuminate(const Vec3& bud) {
  const Scenario& s = model_->scenario();
  const Vec3& target = s.target;
  bud_ = bud;
  total_ = 0;
  complete_ = false;
  if (++stamp_ == 0) {  // wrapped: no stale height or sorted zone may pass for this bud's
    std::fill(column_stamp_.begin(), column_stamp_.end(), 0);
    std::fill(zone_stamp_.begin(), zone_stamp_.end(), 0);
    stamp_ = 1;
  }
  brightest_count_ = 0;

  // Every cube centre lies within radius_ of the bud, and the distance from a threat to the line
  // of sight x -> T moves by at most |x - b| when x moves: a zone farther than radius_ beyond its
  // radius from the line b -> T shadows no cube (the sight index's boxes hold the rest). Which
  // zone shadows does not matter, only whether one does: the list is in the tree's order, and
  // one zone that shadows every cube ends it.
  if (per_bud_) {
    // A few threats: those that can hold some cube of this bud, by one test each per bud.
    near_zones_.clear();
    danger_zones_.clear();
    for (std::uint32_t o = 0; o < s.zones.size(); ++o) {
      const ThreatZone& zone = s.zones[o];
      Vec3 w = zone.center - bud;
      if (zone.shape == ThreatShape::cylinder) w.z() = 0;
      if (w.norm() - radius_ <= model_->radius(o)) near_zones_.push_back(o);
      if (danger_shadow_ && w.norm() - radius_ < zone.radii.danger) danger_zones_.push_back(o);
    }
  }
  // A bud far from every zone (most, on a wide map): its cells' lists are all empty, and the
  // cubes need not look them up. near_zones_ and danger_zones_ are then the empty lists they get.
  no_solid_ = no_danger_ = false;
  if (!per_bud_) {
    const double pad = radius_ + 1e-6 + 1e-9 * (bud.cwiseAbs().maxCoeff() + radius_);
    const Vec3 lo = bud.array() - pad, hi = bud.array() + pad;
    no_solid_ = lookup_->solid.empty_in(lo, hi);
    no_danger_ = danger_shadow_ && lookup_->danger->empty_in(lo, hi);
    near_zones_.clear();
    danger_zones_.clear();
  }
  cast_shadows(bud);
  const HeightField* ground = s.terrain.get();
  // Cubes at or above the terrain's block maximum + R_u cannot touch the ground.
  terrain_floor_ = ground ? ground->max_height_in(bud.x() - radius_, bud.x() + radius_,
                                                  bud.y() - radius_, bud.y() + radius_) +
                                s.uav.safe_radius
                          : -std::numeric_limits<double>::infinity();
  reach2_ = (target - bud).squaredNorm();

  // The cubes in falling order along the lattice direction d nearest to the target's, g^. A cube
  // x = b + o lies at |T - x| >= |g| - o.g^ >= |g| - (o.d + slack) from the target, slack =
  // d_search |g^ - d|; so once even that distance leaves every cube still to come dimmer than
  // the kBrightest-th light found, the search ends.
  const Vec3 g = target - bud;
  const double reach = g.norm();
  const std::size_t d = lattice_->nearest_direction(g);
  const double slack =
      reach > 0 ? radius_ * (g / reach - lattice_->direction(d)).norm() : 2 * radius_;
  const auto& order = lattice_->order(d);
  const auto& along = lattice_->along(d);
  // When one zone shadows every cube, every light is its bound times the shadow factor at most
  // (the danger shadow only dims further): the bounds shrink by that factor, and in a dense scene,
  // where the bright cubes are shadowed, the search ends as early as in an open one. Exactly:
  // rounding keeps the order of products, so a light never exceeds its rounded dimmed bound.
  const double dimmed =
      all_shadowed_ && shadow_factor_ >= 0 && shadow_factor_ <= 1 ? shadow_factor_ : 1.0;
  // A bud some zones shadow in part: its cubes nearest the target are often the shadowed ones,
  // and while they are the brightest found, no bound prunes the unshadowed cubes behind them (a
  // far target leaves every bound within a few per cent of the next). So a shadowed cube waits
  // until the unshadowed have raised the kBrightest-th light, most often above its own; which
  // cubes are the brightest does not depend on the order they are lit in.
  const bool defer_shadowed =
      !all_shadowed_ && !shadow_zones_.empty() && shadow_factor_ >= 0 && shadow_factor_ <= 1;
  deferred_.clear();
  const bool shadow_first = shadow_zones_.size() <= kFewShadows;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t c = order[i];
    if (brightest_count_ == kBrightest) {
      const double nearest = reach - along[i] - slack;
      const double dimmest = brightest_light_[kBrightest - 1];
      if (nearest > 0 && reach2_ / (nearest * nearest) * dimmed < dimmest * (1 - 1e-12)) break;
    }
    const Vec3 centre = bud + lattice_->offset(c);
    const double most = reach2_ / std::max((target - centre).squaredNorm(),
                                           kMinSquaredDistance);  // bound(c), inlined (hot)
    // Dimmer than the kBrightest-th lit cube whatever its shadows: it cannot be among them (a
    // tie could still displace by index, so it is lit).
    if (brightest_count_ == kBrightest && most * dimmed < brightest_light_[kBrightest - 1]) {
      continue;
    }
    ++evaluations_;
    const double floor = brightest_count_ == kBrightest ? brightest_light_[kBrightest - 1] : 0;
    double light = 0;
    if (defer_shadowed && shadow_first) {
      if (shadowed(centre)) {
        deferred_.push_back({c, most, true});
        continue;
      }
      const double before = light_before_shadow(centre, most, floor);
      if (!(before > 0)) continue;
      light = light_after_shadow(c, centre, before, floor, false);
    } else if (defer_shadowed) {
      const double before = light_before_shadow(centre, most, floor);
      if (!(before > 0)) continue;
      if (shadowed(centre)) {
        deferred_.push_back({c, before, false});
        continue;
      }
      light = light_after_shadow(c, centre, before, floor, false);
    } else {
      light = cube_light(c, most, floor);
    }
    if (light > 0) keep_brightest(c, light);
  }
  // The shadowed cubes, in the same order, finished against the floor the others have raised
  // (most of them fall below it at once).
  for (const Deferred& d : deferred_) {
    const double floor = brightest_count_ == kBrightest ? brightest_light_[kBrightest - 1] : 0;
    if (d.light * shadow_factor_ < floor) continue;
    const Vec3 centre = bud + lattice_->offset(d.cube);
    const double before = d.zones_pending ? light_before_shadow(centre, d.light, floor) : d.light;
    if (!(before > 0)) continue;
    ++evaluations_;
    const double light = light_after_shadow(d.cube, centre, before, floor, true);
    if (light > 0) keep_brightest(d.cube, light);
  }
}

void LightField::complete() {
  if (complete_) return;
  total_ = 0;
  for (std::size_t c = 0; c < lattice_->size(); ++c) {
    light_[c] = cube_light(c, bound(c), 0);
    total_ += light_[c];
  }
  evaluations_ += lattice_->size();
  complete_ = true;
}

std::optional<std::size_t> LightField::draw(Rng& rng) {
  complete();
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
  // ObstacleModel::occluded, through the sight index: any zone that occludes b -> T comes within
  // its solid radius of that line, well inside its box.
  bool occluded = last_shadower_ < model_->scenario().zones.size() &&
                  model_->occludes(last_shadower_, bud, target);
  if (!occluded) {
    struct Ask {
      const ObstacleModel* model;
      const Vec3 *bud, *target;
      bool* occluded;
    } ask{model_, &bud, &target, &occluded};
    // One pointer captured, which std::function keeps without allocating.
    lookup_->sight.along(bud, target, [a = &ask](std::size_t o) {
      *a->occluded = a->model->occludes(o, *a->bud, *a->target);
      return !*a->occluded;
    });
  }
  return occluded ? light * shadow_factor_ : light;
}

}  // namespace sprout::plant_growth
