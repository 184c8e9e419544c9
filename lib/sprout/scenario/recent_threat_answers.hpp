#pragma once
// The threat index's answers for the segments this thread asked about last. An exact pass over a
// path often follows another over the same segments: Z3 after the collision check in
// Objective::evaluate, the penalty after smooth Z3 in Objective::surrogate. Each segment's answer
// is then read back instead of searched for in the tree again (at thousands of threats the search
// was a sixth of an evaluation).
#include <cstddef>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout {

// What threats_near(s, a, b, margin, out, /*ordered=*/false) answers, or this thread's
// remembered answer for the same segment of the same index given with a margin m' a little
// above (margin <= m' <= margin + kRecalledSlack). Either holds every threat within
// extent(zone) + margin of the segment (an answer for m' holds those within extent + m'), so it is
// a superset of what the caller's exact test keeps: the results are those of a fresh search.
// Unordered, a threat perhaps twice, as threats_near's unordered answer. The answer is this
// thread's own, valid until its next call (read in place: no copy).
const std::vector<std::size_t>& threats_near_recalled(const Scenario& s, const Vec3& a,
                                                      const Vec3& b, double margin);

// Below this many threats a search costs about what remembering costs (a hundred instructions or
// so): threats_near_recalled answers as threats_near does, unremembered. Measured with callgrind on
// the straight line's exact evaluation in sprout_bench_scaling's 1 km scenes (2026-12-18):
// remembering every answer cost 13% more instructions at 10 threats (where that line is clear and
// nothing is read back), and saved 26% at 100.
inline constexpr std::size_t kMinRecalled = 64;

// Whether s's answers are remembered: it has an index of its zones, of kMinRecalled or more.
inline bool recalls_answers(const Scenario& s) {
  const auto& index = s.threat_index;
  return index && index->size() == s.zones.size() && index->size() >= kMinRecalled;
}

// How much wider than asked a remembered answer may be and still be read back, m: wide enough for
// smooth Z3's blend (threat_smoothing, 1 m by default) and the collision check's reach along a
// path that collides (0), narrow enough that the extra threats cost less to filter than a search.
inline constexpr double kRecalledSlack = 10;

}  // namespace sprout
