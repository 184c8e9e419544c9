// The plant-growth planner's threat lookups (plugins/plant_growth/threat_lookup.hpp) change no
// answer: on random scenes a grid cell holds every zone that can reach its points, in threat
// order, and every cube of the light field is lit exactly as the plain loop over every threat
// lights it (the lookups' lists, the shortcut of a zone that shadows every cube).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <vector>

#include "plant_growth/cube_lattice.hpp"
#include "plant_growth/light_field.hpp"
#include "plant_growth/zone_grid.hpp"
#include "random_threats.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/path/obstacle_model.hpp"
#include "sprout/scenario/scenario.hpp"

using namespace sprout;

namespace {

constexpr double kLookupSide = 2000;  // m, the scenes' square box (0..400 m high)

// `count` random threats over the box (a third of them cylinders, some with radii of their own),
// without a terrain; the scenario's own index is whatever build_derived makes.
std::shared_ptr<Scenario> lookup_scene(std::size_t count, std::uint64_t seed) {
  return test::random_threat_scene(count, kLookupSide, seed, false);
}

const std::size_t kLookupCounts[] = {0, 1, 50, 2000};

}  // namespace

TEST_CASE("plant growth: a grid cell's zones hold every zone that reaches its points, in order") {
  for (const std::size_t count : kLookupCounts) {
    CAPTURE(count);
    const auto s = lookup_scene(count, 600 + count);
    std::vector<double> reach;
    for (const ThreatZone& zone : s->zones) reach.push_back(zone.radii.danger);
    for (const double cell : {7.0, 25.0, 400.0}) {
      CAPTURE(cell);
      const plant_growth::ZoneGrid grid(*s, reach, cell, 0);  // gridded whatever the count
      Rng rng(count + 23);
      for (int q = 0; q < 300; ++q) {
        // Inside the box, on its edges, and beyond it.
        Vec3 p(rng.uniform(-300, kLookupSide + 300), rng.uniform(-300, kLookupSide + 300),
               rng.uniform(-100, 500));
        if (q % 10 == 0) p.x() = kLookupSide;
        if (q % 10 == 1) p.y() = 0;
        if (q % 10 == 2) p.z() = 400;
        CAPTURE(p.transpose());
        const auto zones = grid.at(p);
        CHECK(std::is_sorted(zones.begin(), zones.end()));
        CHECK(std::adjacent_find(zones.begin(), zones.end()) == zones.end());
        for (std::size_t o = 0; o < s->zones.size(); ++o) {
          double l = 0;  // the zone's own distance: 3-D for a sphere, none beyond a cylinder's z
          if (s->zones[o].distance(p, l) && l <= reach[o]) {
            CHECK(std::binary_search(zones.begin(), zones.end(), static_cast<std::uint32_t>(o)));
          }
        }
      }
      CHECK(grid.at(Vec3(NAN, 0, 0)).size() == s->zones.size());  // not a point: every zone
    }
  }
}

namespace {

// A cube's light by the plain loop over every threat, as light_field.hpp states it (eqs. 14-15,
// the danger shadow graded by depth, one shadow dimming once); the scenes have no terrain.
double lookup_plain_light(const ObstacleModel& model, const Vec3& bud, const Vec3& p, double factor,
                          bool danger) {
  const Scenario& s = model.scenario();
  for (int k = 0; k < 3; ++k) {
    if (p[k] < s.bounds.min[k] || p[k] > s.bounds.max[k]) return 0;
  }
  if (p.z() < s.altitude.min || p.z() > s.altitude.max) return 0;
  for (std::size_t o = 0; o < s.zones.size(); ++o) {
    double l = 0;
    if (s.zones[o].distance(p, l) && l <= model.radius(o)) return 0;
  }
  double light = (s.target - bud).squaredNorm() / std::max((s.target - p).squaredNorm(), 1e-12);
  for (std::size_t o = 0; danger && o < s.zones.size(); ++o) {
    double l = 0;
    const ThreatRadii& r = s.zones[o].radii;
    if (s.zones[o].distance(p, l) && l < r.danger) {
      const double depth =
          r.danger > r.hard ? std::min(1.0, (r.danger - l) / (r.danger - r.hard)) : 1.0;
      light *= std::pow(factor, depth);
      break;
    }
  }
  for (std::size_t o = 0; o < s.zones.size(); ++o) {
    if (model.occludes(o, p, s.target)) {
      light *= factor;
      break;
    }
  }
  return light;
}

// The brightest cubes of a plain field, brightest first, ties by index: those a lazy pass keeps.
std::vector<std::size_t> plain_brightest(const std::vector<double>& plain) {
  std::vector<std::size_t> order(plain.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return plain[a] > plain[b]; });
  std::erase_if(order, [&](std::size_t c) { return !(plain[c] > 0); });
  order.resize(std::min(order.size(), plant_growth::LightField::kBrightest));
  return order;
}

// The cubes of a bud at (500, 500, 200), its target at (1500, 500, 200), and how many of them the
// one threat `t` shadows, after checking that each is lit as the plain loop lights it and that
// the lazy pass keeps the plain field's brightest.
struct ShadowCount {
  std::size_t cubes = 0, shadowed = 0;
};

ShadowCount shadowed_cubes(const Threat& t) {
  auto s = lookup_scene(0, 1);
  s->threats = {t};
  s->target = Vec3(1500, 500, 200);
  build_derived(*s);
  const ObstacleModel model(*s, false);
  const plant_growth::CubeLattice lattice(50, 10);
  plant_growth::LightField field(model, lattice, 0.5);
  const Vec3 bud(500, 500, 200);
  field.illuminate(bud);
  std::vector<std::size_t> lazy;
  for (std::size_t r = 0; r < field.lit_count(); ++r) lazy.push_back(field.brightest(r));
  field.complete();
  ShadowCount count{field.size(), 0};
  std::vector<double> plain(field.size());
  for (std::size_t c = 0; c < field.size(); ++c) {
    plain[c] = lookup_plain_light(model, bud, field.centre(c), 0.5, false);
    CHECK(field.light(c) == plain[c]);
    count.shadowed += model.occludes(0, field.centre(c), s->target) ? 1 : 0;
  }
  CHECK(lazy == plain_brightest(plain));
  return count;
}

}  // namespace

TEST_CASE("plant growth: every cube's light is the plain loop's, whatever the lookups skip") {
  for (const std::size_t count :
       {std::size_t{0}, std::size_t{1}, std::size_t{50}, std::size_t{2000}, std::size_t{6000}}) {
    CAPTURE(count);
    const auto s = lookup_scene(count, 700 + count);
    const plant_growth::CubeLattice lattice(50, 10);
    for (const bool sphere : {false, true}) {
      for (const bool danger : {false, true}) {
        CAPTURE(sphere);
        CAPTURE(danger);
        const ObstacleModel model(*s, sphere);
        plant_growth::LightField field(model, lattice, 0.5, danger);
        Rng rng(count + 29);
        for (int q = 0; q < 6; ++q) {
          // Buds anywhere, and next to threats (where cubes fall inside them).
          Vec3 bud(rng.uniform(0, kLookupSide), rng.uniform(0, kLookupSide), rng.uniform(60, 340));
          if (q % 2 == 1 && !s->zones.empty()) {
            const ThreatZone& z = s->zones[rng.index(s->zones.size())];
            bud = z.center + Vec3(rng.normal(), rng.normal(), rng.normal()).normalized() *
                                 (z.obstacle_radius + 15);
          }
          CAPTURE(q);
          field.illuminate(bud);
          std::vector<std::size_t> lazy;
          for (std::size_t r = 0; r < field.lit_count(); ++r) lazy.push_back(field.brightest(r));
          field.complete();
          std::vector<double> plain(field.size());
          for (std::size_t c = 0; c < field.size(); ++c) {
            plain[c] = lookup_plain_light(model, bud, field.centre(c), 0.5, danger);
            CHECK(field.light(c) == plain[c]);
          }
          // The brightest of the lazy pass: the plain field's, brightest first, ties by index.
          CHECK(lazy == plain_brightest(plain));
          const double norm = (s->target - s->start).squaredNorm() /
                              std::max((s->target - bud).squaredNorm(), 1e-12);
          CHECK(field.bud_light(bud) == (model.occluded(bud, s->target) ? norm * 0.5 : norm));
        }
      }
    }
  }
}

TEST_CASE("plant growth: a sphere that shadows nearly every cube leaves the others lit") {
  // A sphere on the line from the bud to the target, a tenth of the way: the line of sight of a
  // cube d = 50 m from the bud passes it within 0.9 d = 45 m of its centre. Of radius 46 it
  // shadows every cube; of radius 44 not those on the far side, which must stay lit.
  for (const double radius : {44.0, 46.0}) {
    CAPTURE(radius);
    Threat t;
    t.center = Vec3(600, 500, 200);
    t.radius = radius;
    const ShadowCount count = shadowed_cubes(t);
    if (radius > 45) CHECK(count.shadowed == count.cubes);
    if (radius < 45) CHECK(count.shadowed < count.cubes);
  }
}

TEST_CASE("plant growth: a cylinder that shadows nearly every cube leaves the others lit") {
  // The same geometry in plan view: a cylinder on the line from the bud to the target, a tenth of
  // the way. Of radius 46 it shadows every cube when its z band holds every line of sight (no
  // limits, or limits around them). In plan view the cubes lie at most 45 m beside the line (the
  // lattice's centres are half a bond off the bud's), so of radius 40 it leaves the outer ones
  // lit. A band that clips the lines (its top within the cubes' heights) must be left to the exact
  // test, cube by cube.
  struct Band {
    double z_min, z_max;
  };
  const double endless = std::numeric_limits<double>::infinity();
  for (const double radius : {40.0, 46.0}) {
    for (const Band band : {Band{-endless, endless}, Band{100, 300}, Band{100, 220}}) {
      CAPTURE(radius);
      CAPTURE(band.z_min);
      CAPTURE(band.z_max);
      Threat t;
      t.shape = ThreatShape::cylinder;
      t.center = Vec3(600, 500, 200);
      t.radius = radius;
      t.z_min = band.z_min;
      t.z_max = band.z_max;
      const ShadowCount count = shadowed_cubes(t);
      const bool holds_every_line = band.z_max > 260;  // cubes reach 250 m, the target 200 m
      if (radius > 45 && holds_every_line) CHECK(count.shadowed == count.cubes);
      if (radius < 45 || !holds_every_line) CHECK(count.shadowed < count.cubes);
    }
  }
}

namespace {

// A point drawn coordinate by coordinate, x first, one draw per statement: the order of a
// constructor's arguments is the compiler's, and the scenes must be the same under every one.
Vec3 uniform_point(Rng& rng, const Vec3& lo, const Vec3& hi) {
  Vec3 p;
  for (int k = 0; k < 3; ++k) p[k] = rng.uniform(lo[k], hi[k]);
  return p;
}

}  // namespace

TEST_CASE("plant growth: a box the grid calls empty gives every point in it an empty list") {
  for (const std::size_t count : {std::size_t{50}, std::size_t{400}}) {
    CAPTURE(count);
    const auto s = lookup_scene(count, 640 + count);
    std::vector<double> reach;
    for (const ThreatZone& zone : s->zones) reach.push_back(zone.radii.danger);
    const plant_growth::ZoneGrid grid(*s, reach, 10, 0);
    Rng rng(count + 41);
    std::size_t empty = 0, full = 0;
    for (int q = 0; q < 400; ++q) {
      const Vec3 c = uniform_point(rng, Vec3(-100, -100, -50),
                                   Vec3(kLookupSide + 100, kLookupSide + 100, 450));
      const Vec3 half = uniform_point(rng, Vec3::Zero(), Vec3(60, 60, 60));
      const Vec3 lo = c - half, hi = c + half;
      CAPTURE(lo.transpose());
      CAPTURE(hi.transpose());
      const bool none = grid.empty_in(lo, hi);
      (none ? empty : full) += 1;
      bool every_list_empty = true;
      for (int k = 0; k < 60; ++k) {
        Vec3 p = uniform_point(rng, lo, hi);
        if (k < 8)
          p = Vec3(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
        if (!grid.at(p).empty()) every_list_empty = false;
      }
      if (none) CHECK(every_list_empty);
    }
    // A box around a zone's centre holds that zone.
    CHECK_FALSE(grid.empty_in(s->zones[0].center, s->zones[0].center));
    // Both answers occur, so the check above is exercised.
    CHECK(empty > 0);
    CHECK(full > 0);
  }
}

TEST_CASE("plant growth: partly shadowed buds keep the plain field's brightest") {
  // A long map and a far target: every bound lies within a few per cent of the next, so the
  // shadowed cubes are set aside until the unshadowed have lit (light_field.cpp). Each bud stands
  // before a zone at its height, off to one side, which shadows some of its cubes. Low cylinders
  // below the line of sight come near it in plan view and so are tested cube by cube, shadowing
  // none: without them a bud has few zones to test, with them more than the field's threshold
  // (it orders the tests differently).
  // Zones at the line's height: few and spread out, so that a bud's line of sight seldom meets
  // another one that shadows all its cubes.
  constexpr std::size_t kAtHeight = 12;
  for (const std::size_t low : {std::size_t{0}, std::size_t{60}}) {
    auto s = std::make_shared<Scenario>();
    s->name = "long";
    s->bounds.min = Vec3(0, 0, 0);
    s->bounds.max = Vec3(20000, 1000, 400);
    s->start = Vec3(10, 500, 200);
    s->target = Vec3(19990, 500, 200);
    s->altitude.min = 0;
    s->altitude.max = 400;
    Rng rng(low + 5);
    for (std::size_t i = 0; i < kAtHeight; ++i) {
      Threat t;
      t.center = uniform_point(rng, Vec3(500, 100, 120), Vec3(19000, 900, 280));
      t.radius = rng.uniform(10, 40);
      if (i % 3 == 0) t.shape = ThreatShape::cylinder;
      if (i % 6 == 0) {
        t.z_min = t.center.z() - 60;
        t.z_max = t.center.z() + 60;
      }
      s->threats.push_back(t);
    }
    for (std::size_t i = 0; i < low; ++i) {
      Threat t;
      t.shape = ThreatShape::cylinder;
      t.center = uniform_point(rng, Vec3(0, 480, 40), Vec3(20000, 520, 40));
      t.radius = rng.uniform(5, 20);
      t.z_min = 0;
      t.z_max = 80;
      s->threats.push_back(t);
    }
    build_derived(*s);
    const plant_growth::CubeLattice lattice(50, 10);
    for (const bool sphere : {false, true}) {
      for (const bool danger : {false, true}) {
        CAPTURE(low);
        CAPTURE(sphere);
        CAPTURE(danger);
        const ObstacleModel model(*s, sphere);
        plant_growth::LightField field(model, lattice, 0.5, danger);
        std::size_t partly = 0;
        for (int q = 0; q < 16; ++q) {
          // Before one of the first kAtHeight zones (at the line's height), its nearest cube clear
          // of its danger zone, its centre off the bud's line of sight by its solid radius give or
          // take 30 m: its shadow, a tube of that radius toward the target, then holds some of
          // the cubes (which lie within 50 m of the bud) and misses others.
          const std::size_t o = rng.index(kAtHeight);
          const ThreatZone& z = s->zones[o];
          const double off = std::max(0.0, model.radius(o) + rng.uniform(-30, 30));
          const double before = z.radii.danger + rng.uniform(60, 200);
          const double side = rng.uniform() < 0.5 ? off : -off;
          const Vec3 bud = z.center + Vec3(-before, side, 0);
          CAPTURE(q);
          CAPTURE(bud.transpose());
          field.illuminate(bud);
          std::vector<std::size_t> lazy;
          for (std::size_t r = 0; r < field.lit_count(); ++r) lazy.push_back(field.brightest(r));
          field.complete();
          std::vector<double> plain(field.size());
          std::size_t shadowed = 0;
          for (std::size_t c = 0; c < field.size(); ++c) {
            plain[c] = lookup_plain_light(model, bud, field.centre(c), 0.5, danger);
            CHECK(field.light(c) == plain[c]);
            for (std::size_t o = 0; o < s->zones.size(); ++o) {
              if (model.occludes(o, field.centre(c), s->target)) {
                ++shadowed;
                break;
              }
            }
          }
          CHECK(lazy == plain_brightest(plain));
          if (shadowed > 0 && shadowed < field.size()) ++partly;
        }
        CHECK(partly >= 6);  // the case this test is about
      }
    }
  }
}
