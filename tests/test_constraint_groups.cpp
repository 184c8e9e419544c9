// The refiners' threat rows near many threats (ConstraintOptions::threat_rows_per_segment): a
// segment keeps rows of its own for its nearest threats and one smooth-maximum row for the rest,
// so no threat in reach is dropped, the group row never reads a violated threat as clear, and its
// gradient is right.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/objective/gradient_check.hpp"
#include "sprout/objective/path_constraints.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/scenario.hpp"

using namespace sprout;

namespace {

// 300 spheres (radius 5-25 m) within 90 m of a 1 km diagonal at 200 m, every fifth a cylinder
// when asked (a cylinder row's gradient is approximate where its ends clip the segment); the path
// is that diagonal, jittered so that no row sits at a kink.
struct CrowdedScene {
  std::shared_ptr<Scenario> scenario = std::make_shared<Scenario>();
  Waypoints path;

  explicit CrowdedScene(bool cylinders = true) {
    Rng rng(7);
    Scenario& s = *scenario;
    s.name = "crowded";
    s.bounds.min = Vec3(0, 0, 0);
    s.bounds.max = Vec3(1000, 1000, 400);
    s.start = Vec3(10, 10, 200);
    s.target = Vec3(990, 990, 200);
    s.altitude.min = 0;
    s.altitude.max = 400;
    const Vec3 along = (s.target - s.start).normalized();
    const Vec3 across = Vec3(-along.y(), along.x(), 0).normalized();
    for (int i = 0; i < 300; ++i) {
      Threat t;
      t.radius = rng.uniform(5, 25);
      const double reach = t.radius + rng.uniform(0, 90);
      const double angle = rng.uniform(0, 2 * M_PI);
      t.center = s.start + along * rng.uniform(50, 1330) +
                 reach * (std::cos(angle) * across + std::sin(angle) * Vec3::UnitZ());
      if (cylinders && i % 5 == 0) {
        t.shape = ThreatShape::cylinder;
        t.z_min = t.center.z() - 40;
        t.z_max = t.center.z() + 40;
      }
      s.threats.push_back(t);
    }
    build_derived(s);
    const std::size_t n = 100;
    for (std::size_t i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) / static_cast<double>(n - 1);
      Vec3 q = s.start + u * (s.target - s.start);
      if (i > 0 && i + 1 < n) q += Vec3(rng.normal(), rng.normal(), rng.normal()) * 2.0;
      path.push_back(q);
    }
  }
};

ConstraintOptions reduced(const Waypoints& near, std::size_t rows_per_segment) {
  ConstraintOptions o;
  o.active_near = near;
  o.threat_activation = 60;
  o.threat_rows_per_segment = rows_per_segment;
  return o;
}

// segment -> the threats its rows cover (own rows and group rows alike).
std::map<std::size_t, std::set<std::size_t>> covered(const PathConstraints& c) {
  std::map<std::size_t, std::set<std::size_t>> out;
  for (const ConstraintInfo& k : c.info()) {
    if (k.kind == ConstraintKind::threat_clearance) out[k.index].insert(k.threat);
    if (k.kind == ConstraintKind::threat_group) {
      for (const std::size_t o : c.group_threats(k)) out[k.index].insert(o);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("constraint groups: each segment keeps its nearest threats' rows and groups the rest") {
  const CrowdedScene scene;
  const Scenario& s = *scene.scenario;
  const PathConstraints every(s, scene.path.size(), reduced(scene.path, 0));
  const PathConstraints grouped(s, scene.path.size(), reduced(scene.path, 4));
  CHECK(covered(grouped) == covered(every));  // no threat in reach is dropped

  std::map<std::size_t, std::size_t> own, groups;
  for (const ConstraintInfo& k : grouped.info()) {
    if (k.kind == ConstraintKind::threat_clearance) ++own[k.index];
    if (k.kind == ConstraintKind::threat_group) {
      ++groups[k.index];
      REQUIRE(own[k.index] == 4);  // a group row only beyond four own rows, which precede it
      // The own rows hold the nearest: no grouped threat is nearer than the farthest own one.
      double farthest_own = -INFINITY;
      for (const ConstraintInfo& r : grouped.info()) {
        if (r.kind != ConstraintKind::threat_clearance || r.index != k.index) continue;
        farthest_own = std::max(farthest_own,
                                segment_distance_lower_bound(s.zones[r.threat], scene.path[k.index],
                                                             scene.path[k.index + 1]) -
                                    s.zones[r.threat].radii.hard);
      }
      for (const std::size_t o : grouped.group_threats(k)) {
        CHECK(
            segment_distance_lower_bound(s.zones[o], scene.path[k.index], scene.path[k.index + 1]) -
                s.zones[o].radii.hard >=
            farthest_own);
      }
    }
  }
  std::size_t crowded = 0;
  for (const auto& [segment, count] : groups) {
    CHECK(count == 1);
    ++crowded;
  }
  CHECK(crowded > 20);  // the scene is dense enough to test something
  for (const auto& [segment, count] : own) CHECK(count <= 4);
  CHECK(grouped.size() < every.size());
}

TEST_CASE("constraint groups: a group row is never below its worst threat, and close above it") {
  const CrowdedScene scene;
  const Scenario& s = *scene.scenario;
  const PathConstraints every(s, scene.path.size(), reduced(scene.path, 0));
  const PathConstraints grouped(s, scene.path.size(), reduced(scene.path, 4));
  // Evaluated on a path pushed 20 m down, into some of the threats.
  Waypoints moved = scene.path;
  for (std::size_t i = 1; i + 1 < moved.size(); ++i) moved[i].z() -= 20;
  std::vector<double> all(every.size()), mine(grouped.size());
  every.evaluate(moved, all.data(), nullptr);
  grouped.evaluate(moved, mine.data(), nullptr);
  std::map<std::pair<std::size_t, std::size_t>, double> pair_value;
  for (std::size_t c = 0; c < every.size(); ++c) {
    const ConstraintInfo& k = every.info()[c];
    if (k.kind == ConstraintKind::threat_clearance) pair_value[{k.index, k.threat}] = all[c];
  }
  const double rho = ConstraintOptions{}.group_sharpness;
  std::size_t violated_groups = 0;
  for (std::size_t c = 0; c < grouped.size(); ++c) {
    const ConstraintInfo& k = grouped.info()[c];
    if (k.kind == ConstraintKind::threat_clearance) {
      CHECK(mine[c] == pair_value.at({k.index, k.threat}));  // own rows are the plain rows
    }
    if (k.kind != ConstraintKind::threat_group) continue;
    double worst = -INFINITY;
    for (const std::size_t o : grouped.group_threats(k)) {
      worst = std::max(worst, pair_value.at({k.index, o}));
    }
    CAPTURE(k.index);
    CHECK(mine[c] >= worst);
    CHECK(mine[c] <=
          worst + std::log(static_cast<double>(grouped.group_threats(k).size())) / rho + 1e-12);
    if (worst > 0) ++violated_groups;
  }
  CHECK(violated_groups > 0);  // some group reads a real violation, and reports it
}

TEST_CASE("constraint groups: a group row's Jacobian block matches finite differences") {
  const CrowdedScene scene(false);
  const Scenario& s = *scene.scenario;
  const PathConstraints grouped(s, scene.path.size(), reduced(scene.path, 2));
  std::vector<double> values(grouped.size()), jac(grouped.jacobian_size());
  std::size_t checked = 0;
  for (std::size_t c = 0; c < grouped.size(); ++c) {
    const ConstraintInfo& k = grouped.info()[c];
    if (k.kind != ConstraintKind::threat_group) continue;
    CAPTURE(k.index);
    std::vector<double> x;
    for (std::size_t q = 0; q < 2; ++q) {
      for (int a = 0; a < 3; ++a) x.push_back(scene.path[k.first_waypoint + q][a]);
    }
    auto f = [&](const double* v, double* grad) {
      Waypoints p = scene.path;
      for (std::size_t q = 0; q < 2; ++q) {
        p[k.first_waypoint + q] = Vec3(v[3 * q], v[3 * q + 1], v[3 * q + 2]);
      }
      std::vector<double> vals(grouped.size()), j(grouped.jacobian_size());
      grouped.evaluate(p, vals.data(), grad ? j.data() : nullptr);
      if (grad) {
        std::copy_n(j.begin() + static_cast<long>(grouped.jacobian_offset(c)), x.size(), grad);
      }
      return vals[c];
    };
    // The tolerance of the other constraints' check (test_gradients.cpp): 1e-5 relative.
    CHECK(check_gradient(f, x, 1e-7, 1e-6).relative_error <= 1e-5);
    ++checked;
  }
  CHECK(checked > 20);
}
