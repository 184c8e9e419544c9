// The threat index (scenario/threat_index.hpp) changes no answer: on random scenes every part
// that asks which threats are near gives exactly what it gives without the index (the plain loop
// over every threat), to the last bit.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "plant_growth/avoidance_cone.hpp"
#include "plant_growth/growth.hpp"
#include "plant_growth/threat_lookup.hpp"
#include "random_threats.hpp"
#include "rrt/rrt_tree.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/objective/path_constraints.hpp"
#include "sprout/path/clearance_push.hpp"
#include "sprout/path/obstacle_model.hpp"
#include "sprout/scenario/threat_index.hpp"

using namespace sprout;

namespace {

constexpr double kSide = 2000;  // m, the scenes' square box (0..400 m high)

// A scene with its index built whatever the count (min_indexed 0), so that the tree answers even
// for one threat.
std::shared_ptr<Scenario> indexed_scene(std::size_t count, std::uint64_t seed) {
  return test::random_threat_scene(count, kSide, seed, true);
}

// The same scene without an index: every query answers with every threat.
std::shared_ptr<Scenario> without_index(const Scenario& s) {
  auto plain = std::make_shared<Scenario>(s);
  plain->threat_index.reset();
  return plain;
}

// Random paths: some across the box, some from threat to threat (so that they collide and pay),
// one straying out of the box.
std::vector<Waypoints> random_paths(const Scenario& s, std::size_t count, Rng& rng) {
  std::vector<Waypoints> paths;
  for (std::size_t p = 0; p < count; ++p) {
    Waypoints path{s.start};
    const std::size_t inner = 3 + rng.index(8);
    for (std::size_t i = 0; i < inner; ++i) {
      Vec3 q(rng.uniform(0, kSide), rng.uniform(0, kSide), rng.uniform(20, 380));
      if (p % 2 == 1 && !s.zones.empty()) {
        const ThreatZone& z = s.zones[rng.index(s.zones.size())];
        q = z.center + Vec3(rng.normal(), rng.normal(), rng.normal()) * z.radii.danger * 0.5;
      }
      if (p == 2) q.x() += kSide;  // out of the box
      path.push_back(q);
    }
    path.push_back(s.target);
    paths.push_back(path);
  }
  return paths;
}

// The horizontal distance from (x, y) of c to the box spanned by a and b.
double box_distance(const Vec3& c, const Vec3& a, const Vec3& b) {
  const double dx = std::max({std::min(a.x(), b.x()) - c.x(), c.x() - std::max(a.x(), b.x()), 0.0});
  const double dy = std::max({std::min(a.y(), b.y()) - c.y(), c.y() - std::max(a.y(), b.y()), 0.0});
  return std::hypot(dx, dy);
}

// The horizontal distance from (x, y) of c to the segment a-b.
double segment_distance(const Vec3& c, const Vec3& a, const Vec3& b) {
  const Vec2 d = (b - a).head<2>(), w = (c - a).head<2>();
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp(w.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (w - t * d).norm();
}

void check_same_violations(const std::vector<Violation>& a, const std::vector<Violation>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CAPTURE(i);
    CHECK(a[i].kind == b[i].kind);
    CHECK(a[i].threat == b[i].threat);
    CHECK(a[i].count == b[i].count);
    CHECK(a[i].segment_or_waypoint == b[i].segment_or_waypoint);
    CHECK(a[i].where == b[i].where);
    CHECK(a[i].worst == b[i].worst);
    CHECK(a[i].message == b[i].message);
  }
}

const std::size_t kCounts[] = {0, 1, 50, 2000};

}  // namespace

TEST_CASE("threat index: a query holds every threat within reach and none far beyond it") {
  for (const std::size_t count : kCounts) {
    CAPTURE(count);
    const auto s = indexed_scene(count, 11 + count);
    Rng rng(5);
    std::vector<std::size_t> near;
    for (int q = 0; q < 200; ++q) {
      const Vec3 a(rng.uniform(-100, kSide + 100), rng.uniform(-100, kSide + 100), 200);
      // Points, short segments, and lines across the map (asked about piece by piece).
      const Vec3 b = q % 3 == 0   ? a
                     : q % 3 == 1 ? Vec3(a + Vec3(rng.normal(), rng.normal(), 0) * 150)
                                  : Vec3(rng.uniform(0, kSide), rng.uniform(0, kSide), 100);
      const double margin = q % 4 == 0 ? 0.0 : rng.uniform(0, 120);
      CAPTURE(q);
      threats_near(*s, a, b, margin, near);
      CHECK(std::is_sorted(near.begin(), near.end()));
      CHECK(std::adjacent_find(near.begin(), near.end()) == near.end());
      for (std::size_t o = 0; o < s->zones.size(); ++o) {
        const double e = ThreatIndex::extent(s->zones[o]);
        const bool found = std::binary_search(near.begin(), near.end(), o);
        // Within reach of the segment: always found. Far beyond the box it spans: never (the
        // boxes are square, hence sqrt 2).
        if (segment_distance(s->zones[o].center, a, b) - e <= margin) CHECK(found);
        if (box_distance(s->zones[o].center, a, b) > std::sqrt(2.0) * (margin + e) + 1) {
          CHECK_FALSE(found);
        }
      }
    }
    threats_near(*s, Vec3(NAN, 0, 0), Vec3(0, 0, 0), 0.0, near);
    CHECK(near.size() == s->zones.size());  // a non-finite query gets every threat
  }
}

TEST_CASE("threat index: the exact evaluation, the surrogate and the penalty are unchanged") {
  for (const std::size_t count : kCounts) {
    CAPTURE(count);
    const auto s = indexed_scene(count, 100 + count);
    const Objective indexed(s), plain(without_index(*s));
    Rng rng(count + 3);
    const std::vector<Waypoints> paths = random_paths(*s, 12, rng);
    for (std::size_t p = 0; p < paths.size(); ++p) {
      CAPTURE(p);
      const Waypoints& path = paths[p];
      const Evaluation a = indexed.evaluate(path), b = plain.evaluate(path);
      CHECK(a.feasible == b.feasible);
      CHECK(a.total == b.total);
      REQUIRE(a.terms.size() == b.terms.size());
      for (std::size_t t = 0; t < a.terms.size(); ++t) CHECK(a.terms[t].value == b.terms[t].value);
      CHECK(a.safety.min_threat_clearance == b.safety.min_threat_clearance);
      check_same_violations(a.safety.violations, b.safety.violations);

      Waypoints ga(path.size(), Vec3::Zero()), gb(path.size(), Vec3::Zero());
      CHECK(indexed.surrogate(path, &ga) == plain.surrogate(path, &gb));
      CHECK(ga == gb);
      std::fill(ga.begin(), ga.end(), Vec3::Zero());
      std::fill(gb.begin(), gb.end(), Vec3::Zero());
      CHECK(feasibility_penalty(indexed.scenario(), path, &ga) ==
            feasibility_penalty(plain.scenario(), path, &gb));
      CHECK(ga == gb);
    }
  }
}

// For each threat count: a random scene with its index and the same scene without one, and
// `paths` random paths through them; `compare(indexed, plain, path, rng)` checks the two agree.
template <class Compare>
void compare_on_random_paths(std::uint64_t scene_seed, std::uint64_t path_seed, std::size_t paths,
                             Compare&& compare) {
  for (const std::size_t count : kCounts) {
    CAPTURE(count);
    const auto s = indexed_scene(count, scene_seed + count);
    const auto plain = without_index(*s);
    Rng rng(count + path_seed);
    for (const Waypoints& path : random_paths(*s, paths, rng)) compare(*s, *plain, path, rng);
  }
}

TEST_CASE("threat index: the refiners' reduced constraint set is unchanged") {
  compare_on_random_paths(
      200, 4, 6, [](const Scenario& s, const Scenario& plain, const Waypoints& path, Rng& rng) {
        ConstraintOptions options;
        options.active_near = path;
        options.threat_activation = rng.uniform(0, 150);
        const PathConstraints a(s, path.size(), options), b(plain, path.size(), options);
        REQUIRE(a.size() == b.size());
        for (std::size_t c = 0; c < a.size(); ++c) {
          CHECK(a.info()[c].kind == b.info()[c].kind);
          CHECK(a.info()[c].index == b.info()[c].index);
          CHECK(a.info()[c].threat == b.info()[c].threat);
          if (a.info()[c].kind == ConstraintKind::threat_group) {
            CHECK(a.group_threats(a.info()[c]) == b.group_threats(b.info()[c]));
          }
        }
      });
}

TEST_CASE("threat index: the smoothing's push out of the threats is unchanged") {
  compare_on_random_paths(
      250, 6, 8, [](const Scenario& s, const Scenario& plain, const Waypoints& path, Rng&) {
        for (const double margin : {0.0, 5.0, 80.0}) {
          CAPTURE(margin);
          CHECK(push_clear(s, path, margin) == push_clear(plain, path, margin));
        }
      });
}

TEST_CASE("threat index: the seeders' obstacle tests and avoidance cones are unchanged") {
  for (const std::size_t count : kCounts) {
    CAPTURE(count);
    const auto s = indexed_scene(count, 300 + count);
    const auto plain = without_index(*s);
    for (const bool sphere : {false, true}) {
      CAPTURE(sphere);
      const ObstacleModel a(*s, sphere), b(*plain, sphere);
      const plant_growth::ThreatLookup lookup(a, 50, 10, true);
      Rng rng(count + 5);
      for (const Waypoints& path : random_paths(*s, 6, rng)) {
        for (std::size_t i = 0; i + 1 < path.size(); ++i) {
          CAPTURE(i);
          CHECK(a.in_threat(path[i]) == b.in_threat(path[i]));
          CHECK(a.free_point(path[i]) == b.free_point(path[i]));
          CHECK(a.segment_clear(path[i], path[i + 1]) == b.segment_clear(path[i], path[i + 1]));
          CHECK(a.occluded(path[i], s->target) == b.occluded(path[i], s->target));
          const auto ca = plant_growth::nearest_cone(a, path[i]);
          const auto cb = plant_growth::nearest_cone(b, path[i]);
          // And from the growth's danger grid (plant_growth/threat_lookup.hpp).
          const auto cc = plant_growth::nearest_cone(a, path[i], lookup.danger->at(path[i]));
          REQUIRE(ca.has_value() == cb.has_value());
          REQUIRE(cc.has_value() == cb.has_value());
          if (ca) {
            CHECK(ca->zone == cb->zone);
            CHECK(ca->axis == cb->axis);
            CHECK(ca->half_angle == cb->half_angle);
            CHECK(cc->zone == cb->zone);
            CHECK(cc->axis == cb->axis);
            CHECK(cc->half_angle == cb->half_angle);
          }
        }
      }
    }
  }
}

TEST_CASE("threat index: MSPGPP's growth and RRT's tree are the same, node for node") {
  for (const std::size_t count : {std::size_t{1}, std::size_t{50}, std::size_t{400}}) {
    CAPTURE(count);
    const auto s = indexed_scene(count, 400 + count);
    const auto plain = without_index(*s);
    plant_growth::GrowthParams params;
    params.threat_sphere = params.avoidance_cone = params.danger_shadow = true;
    params.max_cycles = 300;
    Rng ra(9), rb(9);
    const auto ga = plant_growth::grow(*s, params, ra);
    const auto gb = plant_growth::grow(*plain, params, rb);
    CHECK(ga.path == gb.path);
    CHECK(ga.cycles == gb.cycles);
    CHECK(ga.nodes == gb.nodes);
    CHECK(ga.light_evaluations == gb.light_evaluations);

    const ObstacleModel oa(*s, true), ob(*plain, true);
    const rrt::RrtParams tree_params = rrt::with_derived_step({}, *s);
    Rng ta(13), tb(13);
    const rrt::RrtTree a = rrt::build_tree(*s, oa, tree_params, ta),
                       b = rrt::build_tree(*plain, ob, tree_params, tb);
    CHECK(a.nodes == b.nodes);
    CHECK(a.parent == b.parent);
    CHECK(a.path == b.path);
  }
}

TEST_CASE("threat index: along() visits every threat whose reach meets the segment, once") {
  for (const std::size_t count : kCounts) {
    CAPTURE(count);
    const auto s = indexed_scene(count, 500 + count);
    Rng rng(count + 17);
    // Reaches of their own: a solid radius widened by a search range, as the growth's sight.
    std::vector<double> reach;
    for (const ThreatZone& zone : s->zones) reach.push_back(zone.obstacle_radius + 50);
    for (const std::size_t min_indexed : {std::size_t{0}, ThreatIndex::kMinIndexed}) {
      const ThreatIndex index(s->zones, reach, min_indexed);
      for (int q = 0; q < 100; ++q) {
        CAPTURE(q);
        const Vec3 a(rng.uniform(-100, kSide + 100), rng.uniform(-100, kSide + 100), 200);
        const Vec3 b = q % 4 == 0 ? a : Vec3(rng.uniform(0, kSide), rng.uniform(0, kSide), 90);
        std::vector<std::size_t> seen;
        index.along(a, b, [&](std::size_t o) {
          seen.push_back(o);
          return true;
        });
        std::vector<std::size_t> sorted = seen;
        std::sort(sorted.begin(), sorted.end());
        CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
        for (std::size_t o = 0; o < s->zones.size(); ++o) {
          if (segment_distance(s->zones[o].center, a, b) <= reach[o]) {
            CHECK(std::binary_search(sorted.begin(), sorted.end(), o));
          }
        }
        // A visit that returns false ends the pass.
        std::size_t visits = 0;
        index.along(a, b, [&](std::size_t) { return ++visits < 3; });
        CHECK(visits == std::min<std::size_t>(3, seen.size()));
      }
    }
  }
}
