// Derived threat radii (cost-model §2, paper eqs. 18-19) and the distance each shape measures.
#include <doctest/doctest.h>

#include <cmath>

#include "spec_tolerance.hpp"
#include "sprout/scenario/threat.hpp"

using namespace sprout;
using sprout::test::spec_exact;

TEST_CASE("threat: Table 1 radii 33.333/80 and 50/120") {
  Threat small{};
  small.radius = 20;
  const ThreatRadii a = derive_radii(small, 20.0, 10.0);
  // r = 2 * 20 * 10 / 30, R = 20 + r
  CHECK(a.expansion == spec_exact(40.0 / 3.0));
  CHECK(a.sphere == spec_exact(20.0 + 40.0 / 3.0));
  CHECK(a.hard == spec_exact(100.0 / 3.0));
  CHECK(a.danger == spec_exact(80.0));

  Threat large{};
  large.radius = 30;
  const ThreatRadii b = derive_radii(large, 20.0, 10.0);
  CHECK(b.expansion == spec_exact(20.0));
  CHECK(b.hard == spec_exact(50.0));
  CHECK(b.danger == spec_exact(120.0));
}

TEST_CASE("threat: hard radius never below R_o + R_u, danger never below hard") {
  // R_o == R_u: no expansion, so R = R_o and the hard radius falls back to R_o + R_u.
  Threat t{};
  t.radius = 10;
  const ThreatRadii r = derive_radii(t, 20.0, 10.0);
  CHECK(r.expansion == spec_exact(0.0));
  CHECK(r.hard == spec_exact(20.0));
  CHECK(r.danger == spec_exact(30.0));  // 3 (10 + 0)

  // A hard radius override beyond the derived danger radius lifts the danger radius with it.
  t.hard_radius = 50;
  const ThreatRadii o = derive_radii(t, 20.0, 10.0);
  CHECK(o.hard == spec_exact(50.0));
  CHECK(o.danger == spec_exact(50.0));

  t.danger_radius = 70;
  CHECK(derive_radii(t, 20.0, 10.0).danger == spec_exact(70.0));
}

TEST_CASE("threat: spheres measure 3-D distance, cylinders horizontal distance in their z range") {
  Threat sphere{};
  sphere.center = Vec3(1, 2, 3);
  sphere.radius = 5;
  const ThreatZone zs = make_zone(sphere, 20, 10);
  double l = 0;
  REQUIRE(zs.distance(Vec3(4, 6, 3), l));
  CHECK(l == spec_exact(5.0));
  REQUIRE(zs.distance(Vec3(1, 2, 15), l));
  CHECK(l == spec_exact(12.0));

  Threat cylinder = sphere;
  cylinder.shape = ThreatShape::cylinder;
  cylinder.z_min = 0;
  cylinder.z_max = 10;
  const ThreatZone zc = make_zone(cylinder, 20, 10);
  REQUIRE(zc.distance(Vec3(4, 6, 9.5), l));
  CHECK(l == spec_exact(5.0));
  CHECK_FALSE(zc.distance(Vec3(4, 6, 10.5), l));
  CHECK_FALSE(zc.distance(Vec3(1, 2, -0.1), l));
}
