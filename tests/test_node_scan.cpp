// The exact evaluation's node scan (objective/node_scan.hpp) changes no answer: Z3 (paper eqs.
// 6-8) and the collision check (eq. 7, cost-model §5) equal, to the last bit, the plain loops of
// cost-model §3-§5 over every segment, every threat and every check node, on random scenes of
// spheres and cylinders (with and without z limits), short and long segments, and nodes lying
// exactly on a danger or hard radius.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "random_threats.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/objective/node_scan.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/threat_index.hpp"

using namespace sprout;

namespace {

constexpr double kSide = 600;  // m, the random scenes' square box (0..400 m high)

// Z3 as cost-model §4 defines it: every segment, every threat, every node.
double plain_threat_cost(const Scenario& s, const Waypoints& path) {
  double total = 0;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const SegmentNodes seg(path[j], path[j + 1], s.evaluation.threat_step);
    for (const ThreatZone& zone : s.zones) {
      const double L = zone.radii.danger;
      std::size_t first = 0, last = 0;
      bool any = false;
      double c_d = 0;
      for (std::size_t k = 0; k <= seg.m; ++k) {
        double l = 0;
        if (!zone.distance(seg.node(k), l) || !(l < L)) continue;
        if (!any) first = k;
        any = true;
        last = k;
        c_d += seg.weight(k) * (L - l);
      }
      if (any) total += static_cast<double>(last - first) * seg.spacing / s.uav.speed + c_d;
    }
  }
  return total;
}

// The collisions of cost-model §5 and the minimum clearance, node by node.
struct PlainCollisions {
  double min_clearance = std::numeric_limits<double>::infinity();
  struct Hit {
    std::size_t threat, count, segment;
    Vec3 where;
    double worst;
  };
  std::vector<Hit> hits;  // in order of the first node of each threat
};

PlainCollisions plain_collisions(const Scenario& s, const Waypoints& path) {
  PlainCollisions r;
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const SegmentNodes seg(path[j], path[j + 1], s.evaluation.threat_step);
    for (std::size_t o = 0; o < s.zones.size(); ++o) {
      const ThreatZone& zone = s.zones[o];
      for (std::size_t k = 0; k <= seg.m; ++k) {
        double l = 0;
        if (!zone.distance(seg.node(k), l)) continue;
        r.min_clearance = std::min(r.min_clearance, l - zone.radii.hard);
        if (l > zone.radii.hard) continue;
        const double depth = zone.radii.hard - l;
        auto hit = std::find_if(r.hits.begin(), r.hits.end(),
                                [&](const auto& h) { return h.threat == o; });
        if (hit == r.hits.end()) {
          r.hits.push_back({o, 1, j, seg.node(k), depth});
        } else {
          ++hit->count;
          hit->worst = std::max(hit->worst, depth);
        }
      }
    }
  }
  return r;
}

void check_same(const Scenario& s, const Waypoints& path) {
  CHECK(ThreatTerm().value(s, path) == plain_threat_cost(s, path));
  const SafetyReport report = assess_safety(s, path, false);
  const PlainCollisions plain = plain_collisions(s, path);
  CHECK(report.min_threat_clearance == plain.min_clearance);
  std::vector<const Violation*> hits;
  for (const Violation& v : report.violations) {
    if (v.kind == ViolationKind::threat_collision) hits.push_back(&v);
  }
  REQUIRE(hits.size() == plain.hits.size());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    CAPTURE(i);
    CHECK(*hits[i]->threat == plain.hits[i].threat);
    CHECK(hits[i]->count == plain.hits[i].count);
    CHECK(hits[i]->segment_or_waypoint == plain.hits[i].segment);
    CHECK(hits[i]->where == plain.hits[i].where);
    CHECK(hits[i]->worst == plain.hits[i].worst);
  }
}

std::shared_ptr<Scenario> scene_of(std::vector<Threat> threats, bool indexed) {
  auto s = std::make_shared<Scenario>();
  s->bounds.min = Vec3(0, 0, 0);
  s->bounds.max = Vec3(kSide, kSide, 400);
  s->start = Vec3(1, 1, 200);
  s->target = Vec3(kSide - 1, kSide - 1, 200);
  s->altitude.min = 0;
  s->altitude.max = 400;
  s->threats = std::move(threats);
  build_derived(*s);
  s->threat_index = indexed ? std::make_shared<const ThreatIndex>(s->zones, 0) : nullptr;
  return s;
}

// Paths of short (a few nodes, some below one step) and long segments, crossing the threats.
Waypoints random_path(const Scenario& s, Rng& rng) {
  Waypoints path{s.start};
  const std::size_t inner = 2 + rng.index(10);
  for (std::size_t i = 0; i < inner; ++i) {
    Vec3 q(rng.uniform(0, kSide), rng.uniform(0, kSide), rng.uniform(20, 380));
    const double pick = rng.uniform();
    if (pick < 0.4 && !s.zones.empty()) {
      const ThreatZone& z = s.zones[rng.index(s.zones.size())];
      q = z.center + Vec3(rng.normal(), rng.normal(), rng.normal()) * z.radii.danger * 0.7;
    } else if (pick < 0.7) {
      q = path.back() + Vec3(rng.normal(), rng.normal(), rng.normal()) * rng.uniform(0.01, 4);
    }
    path.push_back(q);
  }
  path.push_back(s.target);
  return path;
}

}  // namespace

TEST_CASE("node scan: a segment's nodes and distances are those of SegmentNodes and distance()") {
  Rng rng(5);
  const auto s = scene_of(test::random_threats(60, kSide, rng), false);
  SegmentScan scan;
  for (int trial = 0; trial < 300; ++trial) {
    const Waypoints path = random_path(*s, rng);
    const SegmentNodes seg(path[0], path[1], rng.uniform() < 0.5 ? 1.0 : rng.uniform(0.05, 7));
    scan.reset(seg);
    const ThreatZone& zone = s->zones[rng.index(s->zones.size())];
    std::size_t visited = 0;
    scan.for_each_distance(zone, NodeRange{0, seg.m}, [&](std::size_t k, double l) {
      CHECK(k == visited);
      ++visited;
      CHECK(scan.node(k) == seg.node(k));
      double expected = 0;
      if (!zone.distance(seg.node(k), expected)) expected = std::numeric_limits<double>::infinity();
      CHECK(l == expected);
      CHECK(scan.distance(zone, k) == expected);
    });
    CHECK(visited == seg.m + 1);
  }
}

TEST_CASE("node scan: every node outside nodes_within's range is farther than the radius") {
  Rng rng(6);
  const auto s = scene_of(test::random_threats(60, kSide, rng), false);
  std::size_t left_out = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const ThreatZone& zone = s->zones[rng.index(s->zones.size())];
    const Vec3 a = zone.center + Vec3(rng.normal(), rng.normal(), rng.normal()) * 80;
    const Vec3 b = rng.uniform() < 0.2
                       ? Vec3(a + Vec3(0, 0, rng.uniform(-50, 50)))  // vertical
                       : Vec3(zone.center + Vec3(rng.normal(), rng.normal(), rng.normal()) * 80);
    const SegmentNodes seg(a, b, 1.0);
    const double r = rng.uniform(0, 100);
    const NodeRange range = nodes_within(zone, seg, r);
    for (std::size_t k = 0; k <= seg.m; ++k) {
      if (!range.empty() && k >= range.lo && k <= range.hi) continue;
      ++left_out;
      double l = 0;
      if (zone.distance(seg.node(k), l)) CHECK(l > r);
    }
    const std::size_t nearest = nearest_node(zone, seg);
    CHECK(nearest <= seg.m);
  }
  CHECK(left_out > 0);  // the ranges do leave nodes out
}

TEST_CASE("node scan: Z3 and the collisions equal the plain loops on random scenes") {
  for (const std::size_t count : {1, 5, 40, 300}) {
    for (const bool indexed : {false, true}) {
      CAPTURE(count);
      CAPTURE(indexed);
      Rng rng(count * 7 + indexed);
      const auto s = scene_of(test::random_threats(count, kSide, rng), indexed);
      for (const double step : {1.0, 0.37, 3.0}) {
        s->evaluation.threat_step = step;
        for (int p = 0; p < 15; ++p) {
          CAPTURE(p);
          check_same(*s, random_path(*s, rng));
        }
      }
    }
  }
}

TEST_CASE("node scan: nodes exactly on a danger or hard radius") {
  // Integer nodes (step 1) along x at y = 3, z = 100, and zones whose radii are met exactly by
  // some of them: a sphere at (10, 0, 100) has l = 5 at x = 6 and 14 (3-4-5) and l = 3 at x = 10;
  // a cylinder at (30, 7) has l = 5 at x = 27 and 33 (and 4 at x = 30).
  auto sphere = [](double x, double y, double z, double hard, double danger) {
    Threat t;
    t.center = Vec3(x, y, z);
    t.radius = 1;
    t.hard_radius = hard;
    t.danger_radius = danger;
    return t;
  };
  Threat cylinder = sphere(30, 7, 0, 4, 5);
  cylinder.shape = ThreatShape::cylinder;
  Threat capped = sphere(50, 0, 0, 3, 5);
  capped.shape = ThreatShape::cylinder;
  capped.z_min = 100;  // a node at z exactly on the limit is measured
  capped.z_max = 100;
  for (const bool indexed : {false, true}) {
    CAPTURE(indexed);
    const auto s = scene_of({sphere(10, 0, 100, 3, 5), cylinder, capped}, indexed);
    const Waypoints path{{0, 3, 100}, {40, 3, 100}, {60, 3, 100}, {60, 3, 101}};
    check_same(*s, path);
    // The sphere's nodes at x = 7..13 are in-zone (l < 5), those at 6 and 14 not; x = 10 is on
    // the hard radius and collides.
    CHECK(ThreatTerm().value(*s, path) > 0);
    CHECK(assess_safety(*s, path, false).min_threat_clearance == 0);
  }
}

TEST_CASE("node scan: surely_beyond is sound: whenever it holds, the segment's bound is >= r") {
  Rng rng(21);
  const auto s = scene_of(test::random_threats(80, kSide, rng), false);
  std::size_t held = 0, doubted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const ThreatZone& zone = s->zones[rng.index(s->zones.size())];
    const Vec3 a = zone.center + Vec3(rng.normal(), rng.normal(), rng.normal()) * 120;
    const Vec3 b = rng.uniform() < 0.2
                       ? Vec3(a + Vec3(0, 0, rng.uniform(-50, 50)))  // vertical
                       : Vec3(a + Vec3(rng.normal(), rng.normal(), rng.normal()) * 60);
    const double bound = segment_distance_lower_bound(zone, a, b);
    // Radii around the bound, and exactly on it, where only the pad decides.
    const double pick = rng.uniform();
    const double r = pick < 0.3   ? bound
                     : pick < 0.6 ? bound * rng.uniform(0.9, 1.1)
                                  : rng.uniform(0, 200);
    const bool beyond = surely_beyond(zone, a, b, r);
    CHECK(beyond == surely_beyond(zone, SegmentBox(a, b), r));  // the per-segment box: the same
    if (beyond) {
      ++held;
      CHECK(bound >= r);
    } else if (bound >= r) {
      ++doubted;
    }
  }
  CHECK(held > 1000);    // the test does skip pairs
  CHECK(doubted > 100);  // ... and leaves the close calls to the exact bound
  // Non-finite geometry or radius: never "surely".
  const ThreatZone& zone = s->zones.front();
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3 far(1e5, 1e5, 1e5);
  CHECK(surely_beyond(zone, far, far, 10.0));
  CHECK_FALSE(surely_beyond(zone, Vec3(inf, 0, 0), far, 10.0));
  CHECK_FALSE(surely_beyond(zone, far, Vec3(0, nan, 0), 10.0));
  CHECK_FALSE(surely_beyond(zone, far, far, inf));
  CHECK_FALSE(surely_beyond(zone, far, far, nan));
}
