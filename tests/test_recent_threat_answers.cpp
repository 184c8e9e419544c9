// The remembered answers of the threat index (scenario/recent_threat_answers.hpp): read back for a
// second pass over the same segment, they still hold every threat the caller's exact test keeps,
// so that the kept threats are those of the plain loop over every threat; an answer is never
// taken for another index's, nor read back when it is much wider than asked.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "random_threats.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/path/check_nodes.hpp"
#include "sprout/scenario/recent_threat_answers.hpp"
#include "sprout/scenario/threat_index.hpp"
#include "sprout/scenario/threats_near_kept.hpp"

using namespace sprout;

namespace {

constexpr double kSide = 1500;  // m

std::shared_ptr<Scenario> indexed_scene(std::size_t count, std::uint64_t seed) {
  return test::random_threat_scene(count, kSide, seed, true);
}

std::vector<std::size_t> sorted_unique(std::vector<std::size_t> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// A segment near a random threat: often with an end exactly on one of its radii (a sphere's
// centre plus the radius along x; a cylinder's the same horizontally), or along the map.
void random_segment(const Scenario& s, Rng& rng, Vec3& a, Vec3& b) {
  const ThreatZone& zone = s.zones[rng.index(s.zones.size())];
  const double pick = rng.uniform();
  if (pick < 0.3) {
    const double r = rng.uniform() < 0.5 ? zone.radii.hard : zone.radii.danger;
    a = zone.center + Vec3(r, 0, 0);
    if (zone.shape == ThreatShape::cylinder) a.z() = rng.uniform(0, 400);
  } else {
    a = zone.center + Vec3(rng.normal(), rng.normal(), rng.normal()) * 100;
  }
  b = pick > 0.9 ? Vec3(rng.uniform(0, kSide), rng.uniform(0, kSide), rng.uniform(0, 400))
                 : Vec3(a + Vec3(rng.normal(), rng.normal(), rng.normal()) * 10);
}

}  // namespace

TEST_CASE("recent threat answers: the threats kept are those of the plain loop, pass after pass") {
  for (const std::size_t count : {1, 40, 1500}) {
    CAPTURE(count);
    const auto s = indexed_scene(count, 31 + count);
    Rng rng(count);
    std::vector<std::size_t> kept, recalled;
    for (int q = 0; q < 300; ++q) {
      CAPTURE(q);
      Vec3 a, b;
      random_segment(*s, rng, a, b);
      // A first pass with one margin, then passes with margins at or below it (read back while
      // within the slack), as the collision check and Z3, or smooth Z3 and the penalty, ask.
      const double first = rng.index(3) == 0 ? 0.0 : rng.uniform(0, 2 * kRecalledSlack);
      for (const double margin : {first, std::max(first - 1, 0.0), first - kRecalledSlack, 0.0}) {
        CAPTURE(margin);
        // Recalled answers hold every threat within reach of the segment.
        recalled = threats_near_recalled(*s, a, b, margin);
        const std::vector<std::size_t> set = sorted_unique(recalled);
        for (std::size_t o = 0; o < s->zones.size(); ++o) {
          const ThreatZone& zone = s->zones[o];
          Vec3 ha = a, hb = b;  // the horizontal distance to the segment
          ha.z() = hb.z() = 0;
          ThreatZone flat = zone;
          flat.center.z() = 0;
          const double horizontal = segment_distance_lower_bound(flat, ha, hb);
          if (horizontal - ThreatIndex::extent(zone) <= std::max(margin, 0.0)) {
            CHECK(std::binary_search(set.begin(), set.end(), o));
          }
        }
        // The callers' exact test on it keeps what it keeps on every threat.
        const auto touches = [&](std::size_t o) {
          const ThreatZone& zone = s->zones[o];
          return segment_distance_lower_bound(zone, a, b) <=
                 zone.radii.hard + std::max(margin, 0.0);
        };
        threats_near_kept(*s, a, b, margin, kept, touches);
        std::vector<std::size_t> plain;
        for (std::size_t o = 0; o < s->zones.size(); ++o) {
          if (touches(o)) plain.push_back(o);
        }
        CHECK(kept == plain);
      }
    }
  }
}

TEST_CASE("recent threat answers: never another index's, never much wider than asked") {
  const Vec3 a(700, 700, 200), b(705, 702, 210);
  std::vector<std::size_t> recalled, fresh;
  std::vector<std::size_t> first_answer;
  {
    const auto s = indexed_scene(800, 1);
    recalled = threats_near_recalled(*s, a, b, 0.0);
    first_answer = sorted_unique(recalled);
  }
  // Another scene's index, perhaps built where the first one was: its own answer.
  const auto t = indexed_scene(800, 2);
  recalled = threats_near_recalled(*t, a, b, 0.0);
  t->threat_index->near(a, b, 0.0, fresh);
  CHECK(sorted_unique(recalled) == fresh);
  CHECK(fresh != first_answer);  // the scenes differ there, so a stale answer would show
  // An answer far wider than asked is not read back: the narrow search's own answer comes.
  recalled = threats_near_recalled(*t, a, b, 10 * kRecalledSlack);
  const std::vector<std::size_t> wide = sorted_unique(recalled);
  recalled = threats_near_recalled(*t, a, b, 0.0);
  CHECK(sorted_unique(recalled) == fresh);
  CHECK(wide.size() > fresh.size());
}
